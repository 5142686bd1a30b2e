import type { RigData } from '../model/types.ts';

/** Colours of a drawn outline's texture. */
export const strokeFill = '#f4c38e';
export const strokeInk = '#3a2e39';

/**
 * The plate drawn under the mesh: for an opaque picture, the picture with the character painted over by
 * the paper around it (or, without a fill, by its background colour), so that a moved part does not leave its rest copy behind. Null when the
 * picture's own alpha (or a drawn outline) already leaves the paper clear.
 */
export function makePlate(picture: CanvasImageSource, rig: RigData, fill: CanvasImageSource | null): HTMLCanvasElement | null {
  if (rig.source === 'alpha' || rig.source === 'stroke') return null;
  const canvas = document.createElement('canvas');
  canvas.width = rig.width;
  canvas.height = rig.height;
  const g = canvas.getContext('2d')!;
  g.drawImage(picture, 0, 0);
  if (fill) {
    // The paper filled in behind the character (analysis size, smooth: upscaling costs nothing visible).
    g.imageSmoothingQuality = 'high';
    g.drawImage(fill, 0, 0, rig.width, rig.height);
    return canvas;
  }
  const [r, gr, b] = rig.background;
  g.fillStyle = g.strokeStyle = `rgb(${r},${gr},${b})`;
  g.lineJoin = 'round';
  // The simplified polygon cuts a little into the traced outline: widen it to cover the ink line.
  g.lineWidth = Math.max(4, 0.008 * Math.max(rig.width, rig.height));
  polygonPath(g, rig.polygon.points);
  g.fill();
  g.stroke();
  return canvas;
}

/** The texture of a drawn outline: a flat fill with the outline inked just inside it. */
export function makeStrokeTexture(rig: RigData): HTMLCanvasElement {
  // Drawn at about 1024 pixels on its long side whatever the frame, so the ink stays sharp on screen.
  const side = Math.max(rig.width, rig.height);
  const k = Math.min(2048 / side, Math.max(1, 1024 / side));
  const canvas = document.createElement('canvas');
  canvas.width = Math.ceil(rig.width * k);
  canvas.height = Math.ceil(rig.height * k);
  const g = canvas.getContext('2d')!;
  g.scale(canvas.width / rig.width, canvas.height / rig.height);
  polygonPath(g, rig.polygon.points);
  g.fillStyle = strokeFill;
  g.fill();
  g.save();
  g.clip();
  g.strokeStyle = strokeInk;
  g.lineJoin = 'round';
  g.lineWidth = 0.014 * side;
  g.stroke();
  g.restore();
  return canvas;
}

function polygonPath(g: CanvasRenderingContext2D, points: Float64Array): void {
  g.beginPath();
  for (let i = 0; i < points.length; i += 2) {
    if (i === 0) g.moveTo(points[i], points[i + 1]);
    else g.lineTo(points[i], points[i + 1]);
  }
  g.closePath();
}
