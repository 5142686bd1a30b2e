import type { Contour, Mask } from '../types.ts';

/** Most problems listed one by one before the rest are summed up. */
const maxListed = 20;

/**
 * Brute-force flood fill of the 8-connected foreground piece holding pixel (x, y): 1 = in the piece.
 * A plain queue over the whole picture, independent of the tracer's run labelling.
 */
export function floodPiece(mask: Mask, x: number, y: number): Uint8Array {
  const { width: w, height: h, data } = mask;
  const inPiece = new Uint8Array(w * h);
  const queue = new Int32Array(w * h);
  let head = 0;
  let tail = 0;
  inPiece[y * w + x] = 1;
  queue[tail++] = y * w + x;
  while (head < tail) {
    const p = queue[head++];
    const px = p % w;
    const py = (p - px) / w;
    for (let dy = -1; dy <= 1; dy++) {
      for (let dx = -1; dx <= 1; dx++) {
        const qx = px + dx;
        const qy = py + dy;
        if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
        const q = qy * w + qx;
        if (data[q] !== 0 && inPiece[q] === 0) {
          inPiece[q] = 1;
          queue[tail++] = q;
        }
      }
    }
  }
  return inPiece;
}

/**
 * Brute-force 4-connected flood fill of the pixels not in the piece, from the given seeds
 * (pixel ids `y * width + x`): 1 = reached. Pixels of other pieces count as background.
 */
export function floodNonPiece(mask: Mask, inPiece: Uint8Array, seeds: readonly number[]): Uint8Array {
  const { width: w, height: h } = mask;
  const reached = new Uint8Array(w * h);
  const queue = new Int32Array(w * h);
  let tail = 0;
  for (const s of seeds) {
    if (inPiece[s] === 0 && reached[s] === 0) {
      reached[s] = 1;
      queue[tail++] = s;
    }
  }
  for (let head = 0; head < tail; head++) {
    const p = queue[head];
    const px = p % w;
    const py = (p - px) / w;
    const next = [px > 0 ? p - 1 : -1, px < w - 1 ? p + 1 : -1, py > 0 ? p - w : -1, py < h - 1 ? p + w : -1];
    for (const q of next) {
      if (q >= 0 && inPiece[q] === 0 && reached[q] === 0) {
        reached[q] = 1;
        queue[tail++] = q;
      }
    }
  }
  return reached;
}

/**
 * Checks that `contour` is exactly the boundary between `inPiece` and `region`: every point is a piece
 * pixel with a 4-neighbour in the region, every such piece pixel is a point, and consecutive points
 * (the closing pair included) are distinct 8-neighbours. With `outsideCounts`, a 4-neighbour outside
 * the picture counts as in the region.
 */
export function checkBoundary(
  mask: Mask, contour: Contour, inPiece: Uint8Array, region: Uint8Array, outsideCounts: boolean,
): string[] {
  const { width: w, height: h } = mask;
  const pts = contour.points;
  const n = pts.length >> 1;
  const problems: string[] = [];
  const add = (msg: string): void => {
    if (problems.length < maxListed) problems.push(msg);
    else if (problems.length === maxListed) problems.push('... and more problems');
  };
  const touchesRegion = (x: number, y: number): boolean => {
    const nb = [[x - 1, y], [x + 1, y], [x, y - 1], [x, y + 1]];
    return nb.some(([qx, qy]) => (qx < 0 || qy < 0 || qx >= w || qy >= h ? outsideCounts : region[qy * w + qx] === 1));
  };
  const onContour = new Uint8Array(w * h);
  for (let i = 0; i < n; i++) {
    const x = pts[2 * i];
    const y = pts[2 * i + 1];
    if (!Number.isInteger(x) || !Number.isInteger(y) || x < 0 || y < 0 || x >= w || y >= h) {
      add(`point ${i} (${x}, ${y}) is not a pixel centre inside the picture`);
      continue;
    }
    onContour[y * w + x] = 1;
    if (inPiece[y * w + x] !== 1) add(`point ${i} (${x}, ${y}) is not a pixel of the traced piece`);
    else if (!touchesRegion(x, y)) add(`point ${i} (${x}, ${y}) has no 4-neighbour on the other side of this boundary`);
    if (n > 1) {
      const j = (i + 1) % n;
      const dx = Math.abs(pts[2 * j] - x);
      const dy = Math.abs(pts[2 * j + 1] - y);
      if (dx > 1 || dy > 1 || (dx === 0 && dy === 0)) add(`points ${i} and ${j} are not distinct 8-neighbours`);
    }
  }
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const p = y * w + x;
      if (inPiece[p] === 1 && onContour[p] === 0 && touchesRegion(x, y)) add(`boundary pixel (${x}, ${y}) is missing from the contour`);
    }
  }
  return problems;
}
