import type { Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import { renderMesh } from '../render/renderMesh.ts';
import { skirtMesh } from '../render/skirtMesh.ts';
import { rankMovedTriangles } from '../render/rankMovedTriangles.ts';
import { orderLayerTriangles } from '../render/orderLayerTriangles.ts';
import type { FrameLayout } from './fitLayout.ts';

/** An opaque background colour `[r, g, b]` (0–255), or transparent. */
export type Background = 'transparent' | readonly [number, number, number];

/** Options of {@link renderFrame}. */
export interface FrameOptions {
  /** Default `transparent`. */
  readonly background?: Background;
  /** Samples per output pixel along each axis (1–4, default 2): edges get `supersample² + 1` levels of coverage. */
  readonly supersample?: number;
}

/** Band drawn outside the mesh's boundary, image pixels: the CDT runs through boundary pixel centres. */
const SKIRT_MARGIN = 2;

/**
 * Renders one frame of a posed character: antialiased, premultiplied-alpha correct, at any size.
 *
 * The mesh (with a 2 px skirt, as `posePicture` does) is texture-mapped by `renderMesh` at `supersample`×
 * the output resolution, in two layers (triangles near their reference place, then those that moved off it,
 * so a moving limb goes over the body; each layer first-wins, the most moved first, so overlaps never blend twice and a
 * limb goes over a body that a solver nudged: `rankMovedTriangles`). The layers are
 * composited source-over, box-filtered down in PREMULTIPLIED alpha (a transparent sample adds no colour, so
 * edges do not darken or fringe), then laid over the background.
 * @param texture The character's texture, straight RGBA (e.g. `cutoutTexture`); rest positions are its pixels.
 * @param rest Rest vertex positions `[x0, y0, ...]`, texture pixels (origin top-left, y down).
 * @param posed Posed positions, same layout, image pixels (mapped to output pixels by `layout`).
 * @param triangles 3 vertex ids per triangle.
 * @param layout Output size and the image → output map (`fitLayout`).
 * @param options Background and supersampling.
 * @param reference Positions that count as "not moved" (default `rest`; pass the rest mesh under the
 *   figure's own transform so a limb is layered by how it moves relative to the body).
 * @returns A new `layout.width × layout.height` straight RGBA picture.
 * @throws HoneError `BAD_ARGUMENT` for mismatched arrays or a supersample outside 1–4.
 * @example renderFrame(texture, puppet.mesh.vertices, posed.vertices, puppet.mesh.triangles, layout, { background: [255, 255, 255] })
 */
export function renderFrame(
  texture: Picture,
  rest: Float64Array,
  posed: Float64Array,
  triangles: Uint32Array,
  layout: FrameLayout,
  options: FrameOptions = {},
  reference: Float64Array = rest,
): Picture {
  const ss = options.supersample ?? 2;
  if (!(Number.isInteger(ss) && ss >= 1 && ss <= 4)) throw new HoneError('BAD_ARGUMENT', `supersample ${ss} is not 1, 2, 3 or 4`);
  if (posed.length !== rest.length || reference.length !== rest.length) throw new HoneError('BAD_ARGUMENT', 'rest, posed and reference differ in length');
  const mesh = skirtMesh(rest, posed, triangles, SKIRT_MARGIN);
  // Output sample centres sit at (i + 0.5) / ss − 0.5 output pixels: shift by that so the box filter is centred.
  const k = layout.scale * ss;
  const shift = (ss - 1) / 2;
  const placed = new Float64Array(mesh.deformed.length);
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < placed.length; i += 2) {
    const x = (placed[i] = mesh.deformed[i] * k + layout.offsetX * ss + shift);
    const y = (placed[i + 1] = mesh.deformed[i + 1] * k + layout.offsetY * ss + shift);
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  // Only output pixels under the mesh's box can hold the character: the layers are rendered over that box alone
  // (in samples, its origin moved to 0), so a small character in a big frame costs little.
  const box = [
    clampInt(Math.floor(minX / ss) - 1, layout.width),
    clampInt(Math.floor(minY / ss) - 1, layout.height),
    clampInt(Math.ceil(maxX / ss) + 1, layout.width),
    clampInt(Math.ceil(maxY / ss) + 1, layout.height),
  ] as const;
  const width = (box[2] - box[0]) * ss;
  const height = (box[3] - box[1]) * ss;
  if (width > 0 && height > 0 && (box[0] !== 0 || box[1] !== 0)) {
    for (let i = 0; i < placed.length; i += 2) {
      placed[i] -= box[0] * ss;
      placed[i + 1] -= box[1] * ss;
    }
  }
  const displacement = rankMovedTriangles(reference, posed, triangles);
  const layerOf = (want: number) => orderLayerTriangles(mesh.triangles, mesh.owners, triangles.length / 3, (o) => Number(displacement[o] > 0) === want, displacement);
  const below = new Uint8Array(width * height * 4);
  const above = new Uint8Array(width * height * 4);
  const drawn = new Uint8Array(width * height);
  // Folded flaps are dropped, as the editor's view drops them, so an export looks like its preview.
  renderMesh(texture, mesh.rest, placed, layerOf(0), { width, height, data: below }, drawn, turnedOver);
  const top = layerOf(1);
  if (top.length > 0) {
    drawn.fill(0);
    renderMesh(texture, mesh.rest, placed, top, { width, height, data: above }, drawn, turnedOver);
  }
  return downsample(below, above, layout.width, layout.height, ss, options.background ?? 'transparent', box);
}

const turnedOver = { dropTurnedOver: true } as const;



/**
 * `above` over `below` per sample, box-filtered ss × ss in premultiplied alpha, over the background. The layers
 * cover `box` (output pixels) only: sample (0, 0) of a layer is the top-left sample of output pixel (box[0], box[1]).
 */
function downsample(
  below: Uint8Array,
  above: Uint8Array,
  width: number,
  height: number,
  ss: number,
  background: Background,
  box: readonly [number, number, number, number],
): Picture {
  const out = new Uint8Array(width * height * 4);
  const sw = (box[2] - box[0]) * ss;
  const n = ss * ss;
  const opaque = background !== 'transparent';
  const [br, bg, bb] = opaque ? background : [0, 0, 0];
  if (opaque) new Uint32Array(out.buffer).fill(((255 << 24) | (bb << 16) | (bg << 8) | br) >>> 0); // little-endian RGBA
  const top = new Uint32Array(above.buffer, above.byteOffset, above.length >> 2);
  const bottom = new Uint32Array(below.buffer, below.byteOffset, below.length >> 2);
  const half = n >> 1;
  for (let y = box[1]; y < box[3]; y++) {
    for (let x = box[0]; x < box[2]; x++) {
      const first = (y - box[1]) * ss * sw + (x - box[0]) * ss;
      const o = 4 * (y * width + x);
      if (ss === 2 && quadDone(top, bottom, first, sw, out, o)) continue;
      // Most pixels lie inside the character, every sample opaque (the top layer's, or the bottom's where the top
      // has nothing): then the pixel is the plain mean of those samples.
      let r = 0, g = 0, b = 0, plain = 0, empty = 0;
      for (let dy = 0, row = first; dy < ss; dy++, row += sw) {
        for (let q = row; q < row + ss; q++) {
          const t = top[q];
          const c = t >>> 24 === 255 ? t : t === 0 ? bottom[q] : 0;
          if (c >>> 24 === 255) {
            r += c & 255;
            g += (c >>> 8) & 255;
            b += (c >>> 16) & 255;
            plain++;
          } else if (c === 0 && t === 0) empty++;
        }
      }
      if (empty === n) continue;
      if (plain === n) {
        out[o] = ((r + half) / n) | 0;
        out[o + 1] = ((g + half) / n) | 0;
        out[o + 2] = ((b + half) / n) | 0;
        out[o + 3] = 255;
        continue;
      }
      blendPixel(below, above, first, sw, ss, out, o, opaque, br, bg, bb);
    }
  }
  return { width, height, data: out };
}

/**
 * The default supersampling (2), unrolled: the four samples of each layer read as words. True when the pixel is
 * done: all four empty (left as background), or all four opaque in one layer (their mean written); false when
 * it needs the full blend.
 */
function quadDone(top: Uint32Array, bottom: Uint32Array, first: number, sw: number, out: Uint8Array, o: number): boolean {
  let w0 = top[first], w1 = top[first + 1], w2 = top[first + sw], w3 = top[first + sw + 1];
  if ((w0 | w1 | w2 | w3) === 0) {
    w0 = bottom[first];
    w1 = bottom[first + 1];
    w2 = bottom[first + sw];
    w3 = bottom[first + sw + 1];
    if ((w0 | w1 | w2 | w3) === 0) return true;
  }
  if ((w0 & w1 & w2 & w3) >>> 24 !== 255) return false;
  out[o] = ((w0 & 255) + (w1 & 255) + (w2 & 255) + (w3 & 255) + 2) >> 2;
  out[o + 1] = (((w0 >>> 8) & 255) + ((w1 >>> 8) & 255) + ((w2 >>> 8) & 255) + ((w3 >>> 8) & 255) + 2) >> 2;
  out[o + 2] = (((w0 >>> 16) & 255) + ((w1 >>> 16) & 255) + ((w2 >>> 16) & 255) + ((w3 >>> 16) & 255) + 2) >> 2;
  out[o + 3] = 255;
  return true;
}

/** One output pixel from its ss × ss samples starting at sample `first`: premultiplied source-over, box filter, background. */
function blendPixel(
  below: Uint8Array,
  above: Uint8Array,
  first: number,
  sw: number,
  ss: number,
  out: Uint8Array,
  o: number,
  opaque: boolean,
  br: number,
  bg: number,
  bb: number,
): void {
  const n = ss * ss;
  // Sums in 0..255² units: colour·α of the top plus the bottom's colour·α·(1 − α_top) (premultiplied source-over).
  let a = 0, r = 0, g = 0, b = 0;
  for (let dy = 0; dy < ss; dy++) {
    let s = 4 * (first + dy * sw);
    for (let dx = 0; dx < ss; dx++, s += 4) {
      const at = above[s + 3];
      const ab = below[s + 3];
      if (at === 0 && ab === 0) continue;
      const wb = ab * (255 - at) * INV255;
      a += at + wb;
      r += above[s] * at + below[s] * wb;
      g += above[s + 1] * at + below[s + 1] * wb;
      b += above[s + 2] * at + below[s + 2] * wb;
    }
  }
  if (opaque) {
    const keep = 1 - a / (255 * n);
    out[o] = (r / (255 * n) + br * keep + 0.5) | 0;
    out[o + 1] = (g / (255 * n) + bg * keep + 0.5) | 0;
    out[o + 2] = (b / (255 * n) + bb * keep + 0.5) | 0;
    out[o + 3] = 255;
  } else if (a > 0) {
    out[o] = (r / a + 0.5) | 0;
    out[o + 1] = (g / a + 0.5) | 0;
    out[o + 2] = (b / a + 0.5) | 0;
    out[o + 3] = (a / n + 0.5) | 0;
  }
}

const INV255 = 1 / 255;

function clampInt(value: number, size: number): number {
  return Math.max(0, Math.min(size, value));
}
