// Test-only polygon generators for the CDT and axis tests (image pixels, y down).
import type { Contour } from '../../src/types.ts';

/** A closed polygon from [x, y] pairs. */
export function polygonOf(points: readonly (readonly [number, number])[]): Contour {
  return { points: Float64Array.from(points.flat()) };
}

/** The same polygon walked the other way round (ids change: point i becomes n - 1 - i). */
export function reversed(polygon: Contour): Contour {
  const p = polygon.points;
  const n = p.length >> 1;
  const out = new Float64Array(p.length);
  for (let i = 0; i < n; i++) {
    out[2 * i] = p[2 * (n - 1 - i)];
    out[2 * i + 1] = p[2 * (n - 1 - i) + 1];
  }
  return { points: out };
}

/** Maps every point of a polygon. */
export function mapPolygon(polygon: Contour, f: (x: number, y: number) => [number, number]): Contour {
  const p = polygon.points;
  const out = new Float64Array(p.length);
  for (let i = 0; i < p.length; i += 2) [out[i], out[i + 1]] = f(p[i], p[i + 1]);
  return { points: out };
}

/** A regular n-gon (all points cocircular: a degenerate Delaunay input). */
export function regularPolygon(n: number, radius = 100, cx = 200, cy = 200): Contour {
  const pts: [number, number][] = [];
  for (let i = 0; i < n; i++) pts.push([cx + radius * Math.cos((2 * Math.PI * i) / n), cy + radius * Math.sin((2 * Math.PI * i) / n)]);
  return polygonOf(pts);
}

/** A star with `arms` tips at radius `outer` and notches at radius `inner`. */
export function starPolygon(arms: number, outer = 100, inner = 40, cx = 200, cy = 200): Contour {
  const pts: [number, number][] = [];
  for (let i = 0; i < 2 * arms; i++) {
    const r = i % 2 === 0 ? outer : inner;
    pts.push([cx + r * Math.cos((Math.PI * i) / arms), cy + r * Math.sin((Math.PI * i) / arms)]);
  }
  return polygonOf(pts);
}

/** A capsule (stadium): a rectangle from x0 to x1, height 2r, with semicircular caps, sampled every ~`step` px. */
export function capsulePolygon(x0 = 100, x1 = 300, cy = 200, r = 30, step = 4): Contour {
  const pts: [number, number][] = [];
  const arc = Math.max(4, Math.round((Math.PI * r) / step));
  const side = Math.max(1, Math.round((x1 - x0) / step));
  for (let i = 0; i < side; i++) pts.push([x0 + ((x1 - x0) * i) / side, cy - r]);
  for (let i = 0; i < arc; i++) {
    const a = -Math.PI / 2 + (Math.PI * i) / arc;
    pts.push([x1 + r * Math.cos(a), cy + r * Math.sin(a)]);
  }
  for (let i = 0; i < side; i++) pts.push([x1 - ((x1 - x0) * i) / side, cy + r]);
  for (let i = 0; i < arc; i++) {
    const a = Math.PI / 2 + (Math.PI * i) / arc;
    pts.push([x0 + r * Math.cos(a), cy + r * Math.sin(a)]);
  }
  return polygonOf(pts);
}

/** A random star-shaped polygon: sorted random angles, random radii (general position). */
export function randomStarPolygon(angles: readonly number[], radii: readonly number[], cx = 200, cy = 200): Contour {
  const order = angles.map((a, i) => [a, radii[i % radii.length]] as const).sort((p, q) => p[0] - q[0]);
  return polygonOf(order.map(([a, r]) => [cx + r * Math.cos(a), cy + r * Math.sin(a)] as [number, number]));
}

/** A grid of cells, row-major, 1 = inside. */
export interface CellGrid {
  readonly width: number;
  readonly height: number;
  readonly cells: Uint8Array;
}

/** Cells of a union of axis-aligned rectangles [x, y, w, h] in cell units. */
export function rectangleCells(width: number, height: number, rects: readonly (readonly [number, number, number, number])[]): CellGrid {
  const cells = new Uint8Array(width * height);
  for (const [x, y, w, h] of rects) for (let j = y; j < y + h; j++) for (let i = x; i < x + w; i++) cells[j * width + i] = 1;
  return { width, height, cells };
}

/**
 * Makes a grid's foreground one simple region: keeps the 4-connected piece holding `seed`, fills its
 * holes and fills one cell of every diagonal-only contact (so its boundary never touches itself).
 */
export function cleanCells(grid: CellGrid, seed: number): CellGrid {
  const { width, height } = grid;
  let cells = keepPiece(grid.cells, width, height, seed);
  for (let changed = true; changed; ) {
    changed = false;
    cells = fillHoles(cells, width, height);
    for (let y = 0; y + 1 < height; y++) {
      for (let x = 0; x + 1 < width; x++) {
        const i = y * width + x;
        const a = cells[i], b = cells[i + 1], c = cells[i + width], d = cells[i + width + 1];
        if (a === d && b === c && a !== b) {
          if (a) cells[i + 1] = 1;
          else cells[i] = 1;
          changed = true;
        }
      }
    }
  }
  return { width, height, cells };
}

function keepPiece(cells: Uint8Array, width: number, height: number, seed: number): Uint8Array {
  const out = new Uint8Array(cells.length);
  if (!cells[seed]) return out;
  const stack = [seed];
  out[seed] = 1;
  while (stack.length) {
    const i = stack.pop()!;
    const x = i % width;
    const next = [x > 0 ? i - 1 : -1, x + 1 < width ? i + 1 : -1, i - width, i + width];
    for (const j of next) if (j >= 0 && j < cells.length && cells[j] && !out[j]) (out[j] = 1), stack.push(j);
  }
  return out;
}

function fillHoles(cells: Uint8Array, width: number, height: number): Uint8Array {
  const outside = new Uint8Array(cells.length);
  const stack: number[] = [];
  for (let i = 0; i < cells.length; i++) {
    const x = i % width, y = (i / width) | 0;
    if ((x === 0 || y === 0 || x === width - 1 || y === height - 1) && !cells[i]) (outside[i] = 1), stack.push(i);
  }
  while (stack.length) {
    const i = stack.pop()!;
    const x = i % width;
    const next = [x > 0 ? i - 1 : -1, x + 1 < width ? i + 1 : -1, i - width, i + width];
    for (const j of next) if (j >= 0 && j < cells.length && !cells[j] && !outside[j]) (outside[j] = 1), stack.push(j);
  }
  const out = new Uint8Array(cells.length);
  for (let i = 0; i < cells.length; i++) out[i] = outside[i] ? 0 : 1;
  return out;
}

/**
 * The outline of a clean cell grid (see `cleanCells`) as a polygon on cell corners scaled by `cell`
 * pixels: only its corners, or with every edge split into pieces of about `spacing` pixels.
 */
export function cellOutline(grid: CellGrid, cell = 10, spacing = 0): Contour {
  const corners = traceCorners(grid);
  const pts: [number, number][] = [];
  for (let i = 0; i < corners.length; i++) {
    const [ax, ay] = corners[i];
    const [bx, by] = corners[(i + 1) % corners.length];
    const pieces = spacing > 0 ? Math.max(1, Math.round((Math.hypot(bx - ax, by - ay) * cell) / spacing)) : 1;
    for (let k = 0; k < pieces; k++) pts.push([(ax + ((bx - ax) * k) / pieces) * cell, (ay + ((by - ay) * k) / pieces) * cell]);
  }
  return polygonOf(pts);
}

/** Follows the cracks between inside and outside cells; returns the corners where the outline turns. */
export function traceCorners(grid: CellGrid): [number, number][] {
  const { width, height, cells } = grid;
  const stride = width + 1;
  const next = new Int32Array(stride * (height + 1)).fill(-1);
  const at = (x: number, y: number) => (x >= 0 && y >= 0 && x < width && y < height ? cells[y * width + x] : 0);
  let start = -1;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (!at(x, y)) continue;
      // Clockwise on screen around each inside cell; edges between two inside cells are skipped.
      if (!at(x, y - 1)) next[y * stride + x] = y * stride + x + 1;
      if (!at(x + 1, y)) next[y * stride + x + 1] = (y + 1) * stride + x + 1;
      if (!at(x, y + 1)) next[(y + 1) * stride + x + 1] = (y + 1) * stride + x;
      if (!at(x - 1, y)) next[(y + 1) * stride + x] = y * stride + x;
      if (start < 0) start = y * stride + x;
    }
  }
  const loop: number[] = [];
  for (let c = start; loop.length === 0 || c !== start; c = next[c]) loop.push(c);
  const corners: [number, number][] = [];
  for (let i = 0; i < loop.length; i++) {
    const p = loop[(i + loop.length - 1) % loop.length], c = loop[i], q = loop[(i + 1) % loop.length];
    if (c - p !== q - c) corners.push([c % stride, Math.floor(c / stride)]);
  }
  return corners;
}

/** A cross (plus sign) of four arms, as the outline of rectangles in 10-px cells, edges split every ~`spacing` px. */
export function crossPolygon(spacing = 5): Contour {
  const grid = rectangleCells(40, 40, [[16, 2, 8, 36], [2, 16, 36, 8]]);
  return cellOutline(grid, 10, spacing);
}

/** A comb: a base bar with `teeth` teeth rising from it, teeth 3 cells wide with 3-cell gaps. */
export function combPolygon(teeth: number, spacing = 5): Contour {
  const rects: [number, number, number, number][] = [[1, 20, 6 * teeth - 1, 5]];
  for (let k = 0; k < teeth; k++) rects.push([1 + 6 * k, 4, 3, 16]);
  return cellOutline(rectangleCells(6 * teeth + 2, 27, rects), 10, spacing);
}

/** An L: a vertical bar and a horizontal foot. */
export function lPolygon(spacing = 5): Contour {
  return cellOutline(rectangleCells(20, 30, [[2, 2, 5, 25], [2, 22, 16, 5]]), 10, spacing);
}

/** A stick figure: head, body, two arms, two legs (6 ends) as the outline of rectangles. */
export function stickFigurePolygon(spacing = 5): Contour {
  const rects: [number, number, number, number][] = [
    [17, 2, 6, 6], // head
    [18, 8, 4, 16], // body
    [4, 11, 14, 3], // left arm
    [22, 11, 14, 3], // right arm
    [14, 24, 4, 14], // left leg
    [22, 24, 4, 14], // right leg
    [14, 22, 12, 3], // hips
  ];
  return cellOutline(rectangleCells(40, 40, rects), 10, spacing);
}
