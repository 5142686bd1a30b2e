import type { Picture } from '../types.ts';
import { HoneError } from '../errors.ts';

/** Sub-pixel precision of the rasteriser: deformed positions snap to 1/256 px so edge tests are exact integers. */
const SUBPIXEL = 256;
/** Deformed positions beyond ±2^16 px are skipped: larger would overflow exact integer edge tests. */
const COORDINATE_LIMIT = 65536;

/**
 * Texture-maps a picture onto a deformed mesh and composites it (source-over) onto a target image.
 *
 * Each triangle is rasterised at its deformed position on pixel centres (pixel (col, row) is the point
 * (col, row)) with the top-left fill rule on positions snapped to 1/256 px, so a pixel centre on an edge
 * shared by two triangles is drawn by exactly one of them: no cracks, no double blending. Each covered
 * pixel is mapped through its barycentric coordinates back to the rest position and the texture is
 * sampled there bilinearly (in premultiplied alpha, so transparent texels do not bleed their colour;
 * clamped at the texture's border). With rest = deformed, a pixel inside the mesh gets the texture's
 * pixel exactly. Either winding works; a triangle whose deformed area is 0 draws nothing. Triangles are
 * drawn in order, later over earlier.
 *
 * @param texture The picture, straight RGBA; rest positions are in its pixels.
 * @param rest Rest positions `[x0, y0, ...]` in texture pixels (origin top-left, y down).
 * @param deformed Deformed positions, same layout and length, in target pixels.
 * @param triangles 3 vertex ids per triangle.
 * @param target Straight RGBA image written in place (`width * height * 4` bytes).
 * @param drawn Optional, `width * height` bytes: when given, a pixel marked 1 is left alone and a pixel
 *   this call draws (with non-zero alpha) is marked 1, so the first triangle to cover a pixel wins and
 *   overlapping triangles never blend twice.
 * @param options `dropTurnedOver`: skip each triangle whose deformed winding is the reverse of its rest winding
 *   (a fold's flap: the fold's other layer covers its place), as the editor's WebGL view culls them. Default false.
 * @throws HoneError `BAD_ARGUMENT` when array sizes do not match.
 * @example renderMesh(picture, mesh.vertices, deformed, mesh.triangles, out)
 */
export function renderMesh(
  texture: Picture,
  rest: Float64Array,
  deformed: Float64Array,
  triangles: Uint32Array,
  target: { width: number; height: number; data: Uint8ClampedArray | Uint8Array },
  drawn?: Uint8Array,
  options: { readonly dropTurnedOver?: boolean } = {},
): void {
  if (drawn && drawn.length !== target.width * target.height) throw new HoneError('BAD_ARGUMENT', 'drawn must hold width × height bytes');
  if (texture.data.length !== texture.width * texture.height * 4 || target.data.length !== target.width * target.height * 4) {
    throw new HoneError('BAD_ARGUMENT', 'picture data must hold width × height × 4 bytes');
  }
  if (rest.length !== deformed.length) {
    throw new HoneError('BAD_ARGUMENT', `rest (${rest.length}) and deformed (${deformed.length}) vertex arrays differ in length`);
  }
  const vertexCount = rest.length >> 1;
  for (let k = 0; k < triangles.length; k++) {
    if (triangles[k] >= vertexCount) throw new HoneError('BAD_ARGUMENT', `triangle vertex ${triangles[k]} is not a vertex`);
  }
  const texels = texelWords(texture);
  // One element type in the hot loop (a Uint8Array view, values are rounded there) keeps it monomorphic.
  const bytes: Target = {
    width: target.width,
    height: target.height,
    data: new Uint8Array(target.data.buffer, target.data.byteOffset, target.data.length),
    drawn: drawn ?? null,
    dropTurnedOver: options.dropTurnedOver === true,
  };
  for (let t = 0; t < triangles.length / 3; t++) {
    drawTriangle(texels, texture, rest, deformed, triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2], bytes);
  }
}

/** Rasterises one triangle (ids i0, i1, i2) with its affine texture map. */
function drawTriangle(
  texels: Uint32Array,
  texture: Picture,
  rest: Float64Array,
  deformed: Float64Array,
  i0: number,
  i1: number,
  i2: number,
  target: Target,
): void {
  const x0 = deformed[2 * i0], y0 = deformed[2 * i0 + 1];
  const x1 = deformed[2 * i1], y1 = deformed[2 * i1 + 1];
  const x2 = deformed[2 * i2], y2 = deformed[2 * i2 + 1];
  if (!(Math.max(Math.abs(x0), Math.abs(y0), Math.abs(x1), Math.abs(y1), Math.abs(x2), Math.abs(y2)) < COORDINATE_LIMIT)) return;
  const ax = Math.round(x0 * SUBPIXEL), ay = Math.round(y0 * SUBPIXEL);
  let bx = Math.round(x1 * SUBPIXEL), by = Math.round(y1 * SUBPIXEL);
  let cx = Math.round(x2 * SUBPIXEL), cy = Math.round(y2 * SUBPIXEL);
  const area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  if (area === 0 || det === 0) return;
  if (target.dropTurnedOver) {
    const restDet = (rest[2 * i1] - rest[2 * i0]) * (rest[2 * i2 + 1] - rest[2 * i0 + 1]) - (rest[2 * i2] - rest[2 * i0]) * (rest[2 * i1 + 1] - rest[2 * i0 + 1]);
    if (restDet * det < 0) return;
  }
  if (area < 0) {
    // Edge tests below assume a positive area: swap two corners (the texture map does not depend on order).
    const sx = bx, sy = by;
    bx = cx; by = cy;
    cx = sx; cy = sy;
  }
  const minX = Math.max(0, Math.ceil(Math.min(ax, bx, cx) / SUBPIXEL));
  const maxX = Math.min(target.width - 1, Math.floor(Math.max(ax, bx, cx) / SUBPIXEL));
  const minY = Math.max(0, Math.ceil(Math.min(ay, by, cy) / SUBPIXEL));
  const maxY = Math.min(target.height - 1, Math.floor(Math.max(ay, by, cy) / SUBPIXEL));
  if (minX > maxX || minY > maxY) return;
  // Affine map deformed → rest, from barycentric coordinates of the unsnapped deformed triangle.
  const l1x = (y2 - y0) / det, l1y = -(x2 - x0) / det;
  const l2x = -(y1 - y0) / det, l2y = (x1 - x0) / det;
  const u0 = rest[2 * i0], v0 = rest[2 * i0 + 1];
  const du1 = rest[2 * i1] - u0, dv1 = rest[2 * i1 + 1] - v0;
  const du2 = rest[2 * i2] - u0, dv2 = rest[2 * i2 + 1] - v0;
  const map: AffineSpan = {
    dudx: l1x * du1 + l2x * du2,
    dudy: l1y * du1 + l2y * du2,
    dvdx: l1x * dv1 + l2x * dv2,
    dvdy: l1y * dv1 + l2y * dv2,
    u: 0,
    v: 0,
  };
  map.u = u0 + map.dudx * (minX - x0) + map.dudy * (minY - y0);
  map.v = v0 + map.dvdx * (minX - x0) + map.dvdy * (minY - y0);
  const px = minX * SUBPIXEL;
  const py = minY * SUBPIXEL;
  // Edge functions at the first pixel centre, biased by -1 off top-left edges so "≥ 0" means covered.
  const e0 = edge(ax, ay, bx, by, px, py), e1 = edge(bx, by, cx, cy, px, py), e2 = edge(cx, cy, ax, ay, px, py);
  const edges: EdgeSteps = {
    e0: e0 + bias(bx - ax, by - ay), e1: e1 + bias(cx - bx, cy - by), e2: e2 + bias(ax - cx, ay - cy),
    sx0: -(by - ay) * SUBPIXEL, sx1: -(cy - by) * SUBPIXEL, sx2: -(ay - cy) * SUBPIXEL,
    sy0: (bx - ax) * SUBPIXEL, sy1: (cx - bx) * SUBPIXEL, sy2: (ax - cx) * SUBPIXEL,
  };
  fillRows(texels, texture.width, texture.height, target, minX, maxX, minY, maxY, edges, map);
}

/** The target as the hot loop sees it: bytes, and the optional first-wins marks. */
interface Target {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
  readonly drawn: Uint8Array | null;
  /** Skip triangles the deformation turns over (see `renderMesh`'s options). */
  readonly dropTurnedOver: boolean;
}

interface AffineSpan {
  readonly dudx: number;
  readonly dudy: number;
  readonly dvdx: number;
  readonly dvdy: number;
  /** Rest position of the pixel (minX, minY). */
  u: number;
  v: number;
}

interface EdgeSteps {
  readonly e0: number;
  readonly e1: number;
  readonly e2: number;
  readonly sx0: number;
  readonly sx1: number;
  readonly sx2: number;
  readonly sy0: number;
  readonly sy1: number;
  readonly sy2: number;
}

/** Twice the signed area of (a, b, p) in snapped units: positive inside a positive-area triangle. */
function edge(ax: number, ay: number, bx: number, by: number, px: number, py: number): number {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/** 0 for a top edge (horizontal, interior below) or a left edge (going up on screen), else -1. */
function bias(dx: number, dy: number): number {
  return dy < 0 || (dy === 0 && dx > 0) ? 0 : -1;
}

/**
 * Walks the bounding box rows; on each, finds the run of covered pixel centres (biased edge values ≥ 0)
 * and shades it: bilinear texture sample at the rest position (premultiplied, clamped to the border),
 * composited source-over. One function on purpose: a call per run would box its doubles and cost a
 * third of the time.
 */
function fillRows(
  texels: Uint32Array,
  tw: number,
  th: number,
  target: Target,
  minX: number,
  maxX: number,
  minY: number,
  maxY: number,
  s: EdgeSteps,
  map: AffineSpan,
): void {
  const { sx0, sx1, sx2, sy0, sy1, sy2 } = s;
  const { dudx, dvdx, dudy, dvdy } = map;
  const out = target.data;
  const drawn = target.drawn;
  const maxU = tw - 1, maxV = th - 1;
  const span = maxX - minX;
  let r0 = s.e0, r1 = s.e1, r2 = s.e2;
  for (let y = minY; y <= maxY; y++, r0 += sy0, r1 += sy1, r2 += sy2) {
    // A triangle is convex: the covered pixels of a row are one run, where each edge function (linear in x,
    // exact integers) is ≥ 0. Its ends are found per edge in closed form rather than by stepping.
    const first = Math.max(runStart(r0, sx0), runStart(r1, sx1), runStart(r2, sx2));
    const last = Math.min(span, runEnd(r0, sx0, span), runEnd(r1, sx1, span), runEnd(r2, sx2, span));
    if (first > last) continue;
    let x = minX + first;
    const end = minX + last;
    let u = map.u + dudx * (x - minX) + dudy * (y - minY);
    let v = map.v + dvdx * (x - minX) + dvdy * (y - minY);
    for (let o = 4 * (y * target.width + x); x <= end; x++, o += 4, u += dudx, v += dvdx) {
      if (drawn !== null && drawn[o >> 2] !== 0) continue;
      const cu = u < 0 ? 0 : u > maxU ? maxU : u;
      const cv = v < 0 ? 0 : v > maxV ? maxV : v;
      const ix = cu | 0, iy = cv | 0;
      const fx = cu - ix, fy = cv - iy;
      const i00 = iy * tw + ix;
      const i10 = ix < maxU ? i00 + 1 : i00;
      const step = iy < maxV ? tw : 0;
      const p00 = texels[i00], p10 = texels[i10], p01 = texels[i00 + step], p11 = texels[i10 + step];
      if ((p00 & p10 & p01 & p11) >>> 24 === 255) {
        // All four texels opaque (the common case inside a character): plain bilinear, nothing shows through.
        const w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
        out[o] = ((p00 & 255) * w00 + (p10 & 255) * w10 + (p01 & 255) * w01 + (p11 & 255) * w11 + 0.5) | 0;
        out[o + 1] = (((p00 >>> 8) & 255) * w00 + ((p10 >>> 8) & 255) * w10 + ((p01 >>> 8) & 255) * w01 + ((p11 >>> 8) & 255) * w11 + 0.5) | 0;
        out[o + 2] = (((p00 >>> 16) & 255) * w00 + ((p10 >>> 16) & 255) * w10 + ((p01 >>> 16) & 255) * w01 + ((p11 >>> 16) & 255) * w11 + 0.5) | 0;
        out[o + 3] = 255;
        if (drawn !== null) drawn[o >> 2] = 1;
        continue;
      }
      const a00 = (p00 >>> 24) * (1 - fx) * (1 - fy);
      const a10 = (p10 >>> 24) * fx * (1 - fy);
      const a01 = (p01 >>> 24) * (1 - fx) * fy;
      const a11 = (p11 >>> 24) * fx * fy;
      const alpha = a00 + a10 + a01 + a11;
      if (alpha <= 0) continue;
      // Premultiplied colour sums (0..255 × 0..255 units) and the destination's weight below the sample.
      const red = (p00 & 255) * a00 + (p10 & 255) * a10 + (p01 & 255) * a01 + (p11 & 255) * a11;
      const green = ((p00 >>> 8) & 255) * a00 + ((p10 >>> 8) & 255) * a10 + ((p01 >>> 8) & 255) * a01 + ((p11 >>> 8) & 255) * a11;
      const blue = ((p00 >>> 16) & 255) * a00 + ((p10 >>> 16) & 255) * a10 + ((p01 >>> 16) & 255) * a01 + ((p11 >>> 16) & 255) * a11;
      const below = out[o + 3] * (255 - alpha) * (1 / 255);
      const inverse = 1 / (alpha + below);
      out[o] = ((red + out[o] * below) * inverse + 0.5) | 0;
      out[o + 1] = ((green + out[o + 1] * below) * inverse + 0.5) | 0;
      out[o + 2] = ((blue + out[o + 2] * below) * inverse + 0.5) | 0;
      out[o + 3] = (alpha + below + 0.5) | 0;
      if (drawn !== null) drawn[o >> 2] = 1;
    }
  }
}

/**
 * The first step k ≥ 0 at which the edge function r + step·k is ≥ 0 (a large number when it never is).
 * All values are exact integers below 2⁵³; the float quotient is only a guess, corrected by exact tests.
 */
function runStart(r: number, step: number): number {
  if (r >= 0) return 0;
  if (step <= 0) return 1 << 30;
  let k = Math.ceil(-r / step);
  while (r + step * k < 0) k++;
  while (k > 0 && r + step * (k - 1) >= 0) k--;
  return k;
}

/** The last step k ≤ `limit` at which r + step·k is still ≥ 0 (−1 when none, from k = 0 on). */
function runEnd(r: number, step: number, limit: number): number {
  if (step >= 0) return r >= 0 || step > 0 ? limit : -1;
  if (r < 0) return -1;
  let k = Math.floor(r / -step);
  if (k >= limit) return limit;
  while (r + step * k < 0) k--;
  while (k < limit && r + step * (k + 1) >= 0) k++;
  return k;
}

/** The texture as one little-endian RGBA word per pixel (R in the low byte), viewed in place when aligned. */
function texelWords(texture: Picture): Uint32Array {
  const { data } = texture;
  if (littleEndian && data.byteOffset % 4 === 0) return new Uint32Array(data.buffer, data.byteOffset, data.length >> 2);
  const words = new Uint32Array(data.length >> 2);
  for (let i = 0; i < words.length; i++) {
    words[i] = (data[4 * i] | (data[4 * i + 1] << 8) | (data[4 * i + 2] << 16) | (data[4 * i + 3] << 24)) >>> 0;
  }
  return words;
}

const littleEndian = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
