import { pushPullFill } from '../render/pushPullFill.ts';

/** A known pixel this much darker (grey levels) than the body's median is ink, not used as a source when others remain. */
const INK_STEP = 64;

/**
 * Fills the place a cut part leaves (the body it hid) from the body's own pixels around it: push-pull from the
 * character's pixels outside that place, leaving out its ink (pixels much darker than the body's median grey,
 * the drawn lines), so the body's colour and paper tone run in, never the background's nor a line smeared grey.
 * @param picture The picture's straight RGBA bytes (`width * height * 4`), read only.
 * @param targets Straight RGBA byte arrays of the same size, each written at the hidden body pixels only (alpha 255).
 * @param width Width in pixels.
 * @param height Height in pixels.
 * @param body `width * height` bytes, 1 = a pixel of the character (as the renderer cuts it out).
 * @param hidden `width * height` bytes, 1 = a pixel the cut part covers at rest (grown over its outline).
 * @example fillHiddenBody(picture.data, [background], w, h, cutout, hidden)
 */
export function fillHiddenBody(
  picture: Uint8Array | Uint8ClampedArray,
  targets: readonly Uint8ClampedArray[],
  width: number,
  height: number,
  body: Uint8Array,
  hidden: Uint8Array,
): void {
  const n = width * height;
  const fill = new Uint8Array(n);
  const grey = new Uint8Array(n);
  const histogram = new Uint32Array(256);
  let any = 0;
  for (let i = 0; i < n; i++) {
    fill[i] = body[i] & hidden[i];
    any |= fill[i];
    grey[i] = Math.min(picture[4 * i], picture[4 * i + 1], picture[4 * i + 2]);
    if (body[i] && !hidden[i]) histogram[grey[i]]++;
  }
  if (!any) return;
  const median = medianOf(histogram);
  const known = new Uint8Array(n);
  let sources = 0;
  for (let i = 0; i < n; i++) {
    known[i] = body[i] && !hidden[i] && grey[i] > median - INK_STEP ? 1 : 0;
    sources += known[i];
  }
  if (sources === 0) for (let i = 0; i < n; i++) known[i] = body[i] && !hidden[i] ? 1 : 0;
  const data = new Uint8ClampedArray(picture);
  pushPullFill(data, width, height, known, fill);
  for (let i = 0; i < n; i++) {
    if (!fill[i]) continue;
    for (const target of targets) {
      target.set(data.subarray(4 * i, 4 * i + 3), 4 * i);
      target[4 * i + 3] = 255;
    }
  }
}

function medianOf(histogram: Uint32Array): number {
  let total = 0;
  for (const c of histogram) total += c;
  let seen = 0;
  for (let v = 0; v < 256; v++) {
    seen += histogram[v];
    if (2 * seen >= total) return v;
  }
  return 255;
}
