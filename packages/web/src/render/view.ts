/** How the picture sits in the canvas: screen (CSS px) = image px × scale + offset. */
export interface View {
  readonly scale: number;
  readonly ox: number;
  readonly oy: number;
  /** Canvas size in CSS pixels. */
  readonly width: number;
  readonly height: number;
}

/** Fits a picture into a canvas with a margin, centred; never enlarges past 4×. */
export function fitView(canvasWidth: number, canvasHeight: number, pictureWidth: number, pictureHeight: number, margin = 24): View {
  const scale = Math.min(4, (canvasWidth - 2 * margin) / pictureWidth, (canvasHeight - 2 * margin) / pictureHeight);
  const s = scale > 0 ? scale : 1;
  return { scale: s, ox: (canvasWidth - pictureWidth * s) / 2, oy: (canvasHeight - pictureHeight * s) / 2, width: canvasWidth, height: canvasHeight };
}

/** Image pixels → canvas CSS pixels. */
export function toScreen(v: View, x: number, y: number): { x: number; y: number } {
  return { x: x * v.scale + v.ox, y: y * v.scale + v.oy };
}

/** Canvas CSS pixels → image pixels. */
export function toImage(v: View, x: number, y: number): { x: number; y: number } {
  return { x: (x - v.ox) / v.scale, y: (y - v.oy) / v.scale };
}
