import { pushPullFill } from '../../../core/src/render/pushPullFill.ts';
import { fillHiddenBody } from '../../../core/src/cuts/fillHiddenBody.ts';
import { enclosedByCuts } from '../../../core/src/cuts/enclosedByCuts.ts';
import type { Picture, TriMesh } from '../../../core/src/types.ts';

/** The cut parts of a rig: its contour CDT (analysis pixels) and, per triangle, 1 when a cut outlines it (`enclosedByCuts` > 0). */
export interface HiddenParts {
  readonly mesh: TriMesh;
  readonly flags: Uint8Array;
}

/**
 * What lies behind the character, for an opaque picture: inside its outline (widened to take the ink
 * line along) the pixels are filled smoothly from the paper around them (core's push-pull fill), except where a cut
 * part lies over the body at rest (an arm folded across the chest): there the body's own pixels run in (core's
 * `fillHiddenBody`, as core's `posePicture` does for the CLI), so a part turned out uncovers body, not paper.
 * Everywhere else the result is transparent, so the page lays it over the full-resolution picture.
 * @param picture The analysed picture, straight RGBA.
 * @param polygon The outer polygon `[x0, y0, ...]` in the same picture's pixels.
 * @param others The outer polygons of the other pieces (Pieces setting), filled behind too.
 * @param hidden The cut parts (none: paper everywhere, as before cuts).
 */
export function fillBehind(picture: Picture, polygon: Float64Array, others: readonly Float64Array[] = [], hidden?: HiddenParts): ImageBitmap {
  const { width, height } = picture;
  const canvas = new OffscreenCanvas(width, height);
  const g = canvas.getContext('2d', { willReadFrequently: true })!;
  g.fillStyle = g.strokeStyle = '#000';
  g.lineJoin = 'round';
  g.beginPath();
  for (const ring of [polygon, ...others]) {
    for (let i = 0; i < ring.length; i += 2) (i === 0 ? g.moveTo(ring[i], ring[i + 1]) : g.lineTo(ring[i], ring[i + 1]));
    g.closePath();
  }
  g.fill();
  // The body as the renderer cuts it out: inside the outline (half-covered edge pixels in).
  const body = maskOf(g.getImageData(0, 0, width, height).data, 128);
  g.lineWidth = Math.max(4, 0.008 * Math.max(width, height));
  g.stroke();
  const hole = maskOf(g.getImageData(0, 0, width, height).data, 1);
  const hides = hidden && hidden.flags.some((f) => f > 0) ? hiddenMask(g, hidden, width, height) : null;
  const data = fillBehindPixels(picture, hole, body, hides);
  g.clearRect(0, 0, width, height);
  g.putImageData(new ImageData(data, width, height), 0, 0);
  return canvas.transferToImageBitmap();
}

/**
 * The pixels of `fillBehind`: push-pull from the paper (pixels outside `hole`) into `hole`, then, where `hidden` and
 * `body` meet, from the body's own pixels around them (core's `fillHiddenBody`); alpha 255 in `hole`, 0 elsewhere.
 * @param picture Straight RGBA, read only.
 * @param hole `width * height` bytes, 1 = behind the character (its outline widened by the ink line).
 * @param body `width * height` bytes, 1 = a pixel of the character.
 * @param hidden `width * height` bytes, 1 = a pixel a cut part covers at rest (grown over its outline); null: none.
 * @returns New straight RGBA bytes, `width * height * 4`.
 */
export function fillBehindPixels(picture: Picture, hole: Uint8Array, body: Uint8Array, hidden: Uint8Array | null): Uint8ClampedArray<ArrayBuffer> {
  const { width, height } = picture;
  const known = new Uint8Array(width * height);
  for (let i = 0; i < known.length; i++) known[i] = hole[i] ^ 1;
  const data = new Uint8ClampedArray(picture.data);
  pushPullFill(data, width, height, known, hole);
  if (hidden) fillHiddenBody(picture.data, [data], width, height, body, hidden);
  for (let i = 0; i < hole.length; i++) data[4 * i + 3] = hole[i] || (hidden && hidden[i] && body[i]) ? 255 : 0;
  return data;
}

/** 0/1 per pixel: 1 where the canvas's alpha is at least `threshold`. */
function maskOf(rgba: Uint8ClampedArray, threshold: number): Uint8Array {
  const out = new Uint8Array(rgba.length >> 2);
  for (let i = 0; i < out.length; i++) out[i] = rgba[4 * i + 3] >= threshold ? 1 : 0;
  return out;
}

/** The flagged triangles drawn at rest, grown by a pixel over their outline (the cut part's ink line goes with it). */
function hiddenMask(g: OffscreenCanvasRenderingContext2D, hidden: HiddenParts, width: number, height: number): Uint8Array {
  const { vertices, triangles } = hidden.mesh;
  g.clearRect(0, 0, width, height);
  g.beginPath();
  for (let t = 0; t < hidden.flags.length; t++) {
    if (!hidden.flags[t]) continue;
    const a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    g.moveTo(vertices[2 * a], vertices[2 * a + 1]);
    g.lineTo(vertices[2 * b], vertices[2 * b + 1]);
    g.lineTo(vertices[2 * c], vertices[2 * c + 1]);
    g.closePath();
  }
  g.lineWidth = 2;
  g.fill();
  g.stroke();
  return maskOf(g.getImageData(0, 0, width, height).data, 1);
}

/** The cut parts of a core rig's main piece (the triangles its cuts outline), or undefined without cuts. */
export function hiddenPartsOf(rig: { readonly mesh: TriMesh; readonly cuts: readonly Float64Array[] }): HiddenParts | undefined {
  return rig.cuts.length > 0 ? { mesh: rig.mesh, flags: enclosedByCuts(rig.mesh, rig.cuts) } : undefined;
}
