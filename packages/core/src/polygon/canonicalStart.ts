/**
 * Chooses where a closed outline starts from its geometry alone, so that the same outline moved by a translation
 * or turned by a multiple of 90°, and traced from another pixel, starts at the same point of the shape.
 *
 * Simplification (Douglas–Peucker keeps point 0) and even resampling (the samples start at point 0) depend on
 * where the outline starts, and so then do the CDT, the chordal axis and the skeleton: a tracer's start (the
 * first pixel in raster order) moves to another part of the shape when the picture turns. The start chosen here
 * is the point farthest from the points' centroid, a feature that moves with the shape and that a small change
 * of the outline moves little (an extremity: a hand, a foot, the top of a head). Ties (a symmetric shape) are
 * broken by comparing, from each tied point on, the sequence of the points' distances to the centroid, and taking
 * the lexicographically smallest: a key that also moves with the shape; tied points with equal sequences are
 * images of one another under a symmetry of the outline, and any of them gives the same result up to it.
 *
 * The distances are compared as `(n·x − Σx)² + (n·y − Σy)²`, n the point count: for pixel-centre outlines (integer
 * coordinates) every term is an integer computed exactly, so a translated or turned outline gets exactly the same
 * keys and the same start.
 * @param points `[x0, y0, ...]`, image pixels, a closed outline without a repeated closing point.
 * @returns The index of the start point (0 for fewer than 2 points).
 * @example const s = canonicalStart(traceContours(mask).outer.points) // rotate the outline to start at s
 */
export function canonicalStart(points: Float64Array): number {
  const n = points.length >> 1;
  if (n < 2) return 0;
  const key = centroidKeys(points);
  let best = 0;
  for (let i = 1; i < n; i++) if (key[i] > key[best]) best = i;
  const tied: number[] = [];
  for (let i = 0; i < n; i++) if (key[i] === key[best]) tied.push(i);
  let start = tied[0];
  for (let k = 1; k < tied.length; k++) if (compareFrom(key, tied[k], start) < 0) start = tied[k];
  return start;
}

/** Per point, n² times its squared distance to the centroid, computed as `(n·x − Σx)² + (n·y − Σy)²`. */
function centroidKeys(points: Float64Array): Float64Array {
  const n = points.length >> 1;
  let sx = 0;
  let sy = 0;
  for (let i = 0; i < n; i++) {
    sx += points[2 * i];
    sy += points[2 * i + 1];
  }
  const key = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const dx = n * points[2 * i] - sx;
    const dy = n * points[2 * i + 1] - sy;
    key[i] = dx * dx + dy * dy;
  }
  return key;
}

/** Compares the key sequences starting at a and at b (cyclically): negative when a's is lexicographically smaller. */
function compareFrom(key: Float64Array, a: number, b: number): number {
  const n = key.length;
  for (let k = 0; k < n; k++) {
    const d = key[(a + k) % n] - key[(b + k) % n];
    if (d !== 0) return d;
  }
  return 0;
}
