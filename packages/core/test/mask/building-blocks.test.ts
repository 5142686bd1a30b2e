import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { labelComponents } from '../../src/mask/labelComponents.ts';
import { fillHoles } from '../../src/mask/fillHoles.ts';
import { keepLargestPiece } from '../../src/mask/keepLargestPiece.ts';
import { dropSpecks } from '../../src/mask/dropSpecks.ts';
import { morphology } from '../../src/mask/morphology.ts';
import { squaredDistanceTransform } from '../../src/mask/squaredDistanceTransform.ts';
import { boxMean } from '../../src/mask/boxMean.ts';
import { adaptiveThreshold } from '../../src/mask/adaptiveThreshold.ts';
import { alphaRuns } from '../../src/mask/alphaRuns.ts';
import { colourRuns } from '../../src/mask/colourRuns.ts';
import { medianStrokeWidth } from '../../src/mask/medianStrokeWidth.ts';
import type { RunList } from '../../src/mask/pushRun.ts';

/** Parses rows of '#' (1) and '.' (0). */
function grid(rows: string[]): { data: Uint8Array; width: number; height: number } {
  const width = rows[0].length;
  const height = rows.length;
  const data = new Uint8Array(width * height);
  rows.forEach((r, y) => [...r].forEach((c, x) => (data[y * width + x] = c === '#' ? 1 : 0)));
  return { data, width, height };
}

/** Reference labelling by flood fill: piece id per pixel (-1 for other pixels). */
function floodLabels(mask: Uint8Array, w: number, h: number, value: number, conn: 4 | 8): Int32Array {
  const lab = new Int32Array(w * h).fill(-1);
  let next = 0;
  const steps = conn === 8 ? [[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [1, -1], [-1, 1], [-1, -1]] : [[1, 0], [-1, 0], [0, 1], [0, -1]];
  for (let s = 0; s < w * h; s++) {
    if (mask[s] !== value || lab[s] >= 0) continue;
    const stack = [s];
    lab[s] = next;
    while (stack.length) {
      const p = stack.pop()!;
      const x = p % w, y = (p / w) | 0;
      for (const [dx, dy] of steps) {
        const nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const q = ny * w + nx;
        if (mask[q] === value && lab[q] < 0) {
          lab[q] = next;
          stack.push(q);
        }
      }
    }
    next++;
  }
  return lab;
}

/** Piece id per pixel from the run labelling. */
function runLabels(mask: Uint8Array, w: number, h: number, value: 0 | 1, conn: 4 | 8): Int32Array {
  const c = labelComponents(mask, w, h, value, conn);
  const lab = new Int32Array(w * h).fill(-1);
  for (let k = 0; k < c.runCount; k++) for (let x = c.runs[4 * k + 1]; x < c.runs[4 * k + 2]; x++) lab[c.runs[4 * k] * w + x] = c.runs[4 * k + 3];
  return lab;
}

/** True when two labellings are the same partition. */
function samePartition(a: Int32Array, b: Int32Array): boolean {
  const ab = new Map<number, number>();
  const ba = new Map<number, number>();
  for (let i = 0; i < a.length; i++) {
    if ((a[i] < 0) !== (b[i] < 0)) return false;
    if (a[i] < 0) continue;
    if ((ab.get(a[i]) ?? b[i]) !== b[i] || (ba.get(b[i]) ?? a[i]) !== a[i]) return false;
    ab.set(a[i], b[i]);
    ba.set(b[i], a[i]);
  }
  return true;
}

const randomMask = fc
  .record({ w: fc.integer({ min: 1, max: 24 }), h: fc.integer({ min: 1, max: 24 }), density: fc.double({ min: 0.05, max: 0.95, noNaN: true }), seed: fc.integer() })
  .map(({ w, h, density, seed }) => {
    let s = seed >>> 0;
    const data = new Uint8Array(w * h);
    for (let i = 0; i < data.length; i++) {
      s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
      data[i] = s / 4294967296 < density ? 1 : 0;
    }
    return { data, w, h };
  });

describe('labelComponents', () => {
  it('joins diagonal neighbours with 8-connectivity only', () => {
    const g = grid(['#..', '.#.', '..#']);
    expect(labelComponents(g.data, g.width, g.height, 1, 8).count).toBe(1);
    expect(labelComponents(g.data, g.width, g.height, 1, 4).count).toBe(3);
    expect(labelComponents(g.data, g.width, g.height, 0, 4).count).toBe(2);
    expect(labelComponents(g.data, g.width, g.height, 0, 8).count).toBe(1);
  });

  it('gives areas and border contact', () => {
    const g = grid(['##....', '......', '..###.', '..#.#.', '..###.', '......']);
    const c = labelComponents(g.data, g.width, g.height, 1, 8);
    expect(c.count).toBe(2);
    expect([...c.areas].sort()).toEqual([2, 8]);
    expect([...c.touchesBorder]).toEqual([1, 0]);
  });

  it('handles a mask that is all foreground (one run per row, scanned once)', () => {
    const data = new Uint8Array(300 * 200).fill(1);
    const c = labelComponents(data, 300, 200, 1, 8);
    expect(c.count).toBe(1);
    expect(c.runCount).toBe(200);
    expect(c.areas[0]).toBe(60000);
  });

  it('matches a flood-fill reference on random masks (both values, both connectivities)', () => {
    fc.assert(
      fc.property(randomMask, fc.constantFrom(0 as const, 1 as const), fc.constantFrom(4 as const, 8 as const), ({ data, w, h }, value, conn) => {
        return samePartition(runLabels(data, w, h, value, conn), floodLabels(data, w, h, value, conn));
      }),
      { numRuns: 300 },
    );
  });
});

describe('fillHoles', () => {
  it('fills a closed ring but not a notch open to the outside', () => {
    const g = grid(['.....', '.###.', '.#.#.', '.###.', '.....', '.#.#.', '.###.']);
    const out = fillHoles(g.data, g.width, g.height);
    expect(out[2 * 5 + 2]).toBe(1);
    expect(out[5 * 5 + 2]).toBe(0);
  });

  it('treats a diagonal gap as closed (8-connected outline, 4-connected background)', () => {
    const g = grid(['.....', '..#..', '.#.#.', '..#..', '.....']);
    expect(fillHoles(g.data, g.width, g.height)[2 * 5 + 2]).toBe(1);
  });

  it('leaves no hole and only adds pixels (random masks)', () => {
    fc.assert(
      fc.property(randomMask, ({ data, w, h }) => {
        const out = fillHoles(data, w, h);
        for (let i = 0; i < data.length; i++) if (data[i] && !out[i]) return false;
        const bg = labelComponents(out, w, h, 0, 4);
        return [...bg.touchesBorder].every((t) => t === 1);
      }),
      { numRuns: 200 },
    );
  });
});

describe('keepLargestPiece and dropSpecks', () => {
  it('keeps the largest piece only', () => {
    const g = grid(['##...#', '##....', '......', '...###']);
    const kept = keepLargestPiece(g.data, g.width, g.height);
    expect(kept).toEqual({ area: 4, runs: 2 });
    expect([...g.data].reduce((a, b) => a + b, 0)).toBe(4);
  });

  it('drops pieces below the fraction and keeps the others', () => {
    const g = grid(['####.#', '####..', '......', '##....']);
    expect(dropSpecks(g.data, g.width, g.height, 0.2)).toBe(1);
    expect(g.data[5]).toBe(0);
    expect(g.data[18]).toBe(1);
  });
});

describe('squaredDistanceTransform', () => {
  it('equals brute force on random masks', () => {
    fc.assert(
      fc.property(randomMask, fc.constantFrom(0 as const, 1 as const), ({ data, w, h }, value) => {
        const d = squaredDistanceTransform(data, w, h, value);
        for (let y = 0; y < h; y++) {
          for (let x = 0; x < w; x++) {
            let best = 1e20;
            for (let v = 0; v < h; v++) for (let u = 0; u < w; u++) if (data[v * w + u] === value) best = Math.min(best, (u - x) ** 2 + (v - y) ** 2);
            if (d[y * w + x] !== best) return false;
          }
        }
        return true;
      }),
      { numRuns: 150 },
    );
  });
});

describe('morphology', () => {
  it('dilates a point into a disc of the radius', () => {
    const w = 11;
    const m = new Uint8Array(w * w);
    m[5 * w + 5] = 1;
    const out = morphology(m, w, w, 'dilate', 3);
    let count = 0;
    for (let y = 0; y < w; y++) for (let x = 0; x < w; x++) {
      expect(out[y * w + x]).toBe((x - 5) ** 2 + (y - 5) ** 2 <= 9 ? 1 : 0);
      count += out[y * w + x];
    }
    expect(count).toBe(29);
  });

  it('dilation and erosion equal a brute-force disc test (random masks, fractional radii)', () => {
    fc.assert(
      fc.property(randomMask, fc.double({ min: 0.5, max: 6, noNaN: true }), ({ data, w, h }, r) => {
        const toOne = squaredDistanceTransform(data, w, h, 1);
        const toZero = squaredDistanceTransform(data, w, h, 0);
        const dl = morphology(data, w, h, 'dilate', r);
        const er = morphology(data, w, h, 'erode', r);
        for (let i = 0; i < data.length; i++) {
          if (dl[i] !== (toOne[i] <= r * r ? 1 : 0)) return false;
          if (er[i] !== (toZero[i] <= r * r ? 0 : 1)) return false;
        }
        return true;
      }),
      { numRuns: 200 },
    );
  });

  it('closing bridges a gap narrower than twice the radius and does not erode the border', () => {
    const g = grid(['##..##', '##..##', '##..##']);
    const out = morphology(g.data, g.width, g.height, 'close', 1.5);
    expect([...out]).toEqual(new Array(18).fill(1));
  });

  it('erosion is the complement of the dilation of the complement; closing only adds, opening only removes', () => {
    fc.assert(
      fc.property(randomMask, fc.integer({ min: 0, max: 4 }), ({ data, w, h }, r) => {
        const inv = data.map((v) => 1 - v);
        const er = morphology(data, w, h, 'erode', r);
        const dl = morphology(inv, w, h, 'dilate', r);
        const close = morphology(data, w, h, 'close', r);
        const open = morphology(data, w, h, 'open', r);
        for (let i = 0; i < data.length; i++) {
          if (er[i] !== 1 - dl[i]) return false;
          if (data[i] && !close[i]) return false;
          if (!data[i] && open[i]) return false;
        }
        return true;
      }),
      { numRuns: 150 },
    );
  });
});

describe('boxMean and adaptiveThreshold', () => {
  it('boxMean equals a direct windowed mean, weighted and clipped', () => {
    const w = 9, h = 7;
    const v = Float64Array.from({ length: w * h }, (_, i) => (i * 37) % 11);
    const wt = Float64Array.from({ length: w * h }, (_, i) => (i % 3 === 0 ? 0 : 1));
    const m = boxMean(v, w, h, 2, wt, new Float64Array(w * h).fill(-1));
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      let s = 0, c = 0;
      for (let yy = Math.max(0, y - 2); yy <= Math.min(h - 1, y + 2); yy++) for (let xx = Math.max(0, x - 2); xx <= Math.min(w - 1, x + 2); xx++) {
        s += v[yy * w + xx] * wt[yy * w + xx];
        c += wt[yy * w + xx];
      }
      expect(m[y * w + x]).toBeCloseTo(c > 0 ? s / c : -1, 9);
    }
  });

  it('finds a faint line on paper lit unevenly (a strong gradient) and nothing else', () => {
    const w = 200, h = 100;
    const grey = new Uint8Array(w * h);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      const paper = 120 + (x * 100) / w; // 120 … 220 across the sheet
      grey[y * w + x] = Math.round(paper - (y >= 48 && y < 51 ? 30 : 0) + ((x * 7 + y * 13) % 5) - 2);
    }
    const { ink, noise } = adaptiveThreshold(grey, w, h, { radius: 12, contrast: 4.5 });
    expect(noise).toBeGreaterThan(0.9);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) expect(ink[y * w + x]).toBe(y >= 48 && y < 51 ? 1 : 0);
  });
});

/** The 0/1 mask that a run list covers. */
function paintRuns(list: RunList, w: number, h: number): Uint8Array {
  const m = new Uint8Array(w * h);
  for (let k = 0; k < list.runCount; k++) m.fill(1, list.runs[4 * k] * w + list.runs[4 * k + 1], list.runs[4 * k] * w + list.runs[4 * k + 2]);
  return m;
}

describe('alphaRuns and colourRuns', () => {
  // Pictures made of a few colours (so that flat-fill shortcuts are exercised), some transparent.
  const palette = [
    [255, 255, 255, 255], [250, 250, 250, 255], [0, 0, 0, 255], [200, 30, 30, 255], [255, 255, 255, 0], [0, 0, 0, 100], [240, 240, 230, 200],
  ];
  const picture = fc
    .record({ w: fc.integer({ min: 1, max: 20 }), h: fc.integer({ min: 1, max: 20 }), seed: fc.integer() })
    .map(({ w, h, seed }) => {
      let s = seed >>> 0;
      const data = new Uint8Array(w * h * 4);
      let c = 0;
      for (let i = 0; i < w * h; i++) {
        s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
        if (s % 3 === 0) c = (s >>> 8) % palette.length; // runs of one colour, broken now and then
        data.set(palette[c], 4 * i);
      }
      return { width: w, height: h, data };
    });

  it('cover exactly the pixels of the per-pixel tests, with sorted, separate runs', () => {
    fc.assert(
      fc.property(picture, fc.integer({ min: 0, max: 100 }), (p, tol) => {
        const n = p.width * p.height;
        const a = paintRuns(alphaRuns(p), p.width, p.height);
        const found = colourRuns(p, 255, 255, 255, tol);
        const c = paintRuns(found, p.width, p.height);
        let transparent = 0;
        for (let i = 0; i < n; i++) {
          const [r, g, b, al] = p.data.subarray(4 * i, 4 * i + 4);
          if (al < 128) transparent++;
          if (a[i] !== (al > 127 ? 1 : 0)) return false;
          if (c[i] !== (al > 127 && 255 - r + 255 - g + 255 - b > tol ? 1 : 0)) return false;
        }
        for (let k = 1; k < found.runCount; k++) {
          const same = found.runs[4 * k] === found.runs[4 * k - 4];
          if (same && found.runs[4 * k + 1] <= found.runs[4 * k - 2]) return false;
        }
        return found.transparent === transparent;
      }),
      { numRuns: 300 },
    );
  });

  it('work on an unaligned view of the bytes (byte-wise path)', () => {
    const buf = new Uint8Array(1 + 3 * 2 * 4);
    const p = { width: 3, height: 2, data: buf.subarray(1) };
    p.data.set([255, 255, 255, 255, 0, 0, 0, 255, 0, 0, 0, 0, 9, 9, 9, 255, 255, 255, 255, 255, 255, 255, 255, 255]);
    expect([...paintRuns(alphaRuns(p), 3, 2)]).toEqual([1, 1, 0, 1, 1, 1]);
    const c = colourRuns(p, 255, 255, 255, 48);
    expect([...paintRuns(c, 3, 2)]).toEqual([0, 1, 0, 1, 0, 0]);
    expect(c.transparent).toBe(1);
  });
});

describe('medianStrokeWidth', () => {
  /** A square ring of stroke `t` inside an `n` × `n` picture, 2 px from its edges. */
  function ring(n: number, t: number): Uint8Array {
    const m = new Uint8Array(n * n);
    for (let y = 2; y < n - 2; y++) for (let x = 2; x < n - 2; x++) if (Math.min(x - 2, y - 2, n - 3 - x, n - 3 - y) < t) m[y * n + x] = 1;
    return m;
  }

  it('gives a ring its stroke, whatever the length of its sides, and a filled square its side', () => {
    for (const [n, t] of [[20, 1], [40, 3], [120, 7]] as const) expect(medianStrokeWidth(ring(n, t), n, n, [0, 0, n, n])).toBe(t);
    const square = grid(['......', '.####.', '.####.', '.####.', '.####.', '......']);
    expect(medianStrokeWidth(square.data, 6, 6, [1, 1, 5, 5])).toBe(4);
    expect(medianStrokeWidth(new Uint8Array(36), 6, 6, [0, 0, 6, 6])).toBe(0);
  });

  // The mean horizontal run, which isOutline takes, is pulled up by a drawing's long horizontal strokes; this is not.
  it('measures a long horizontal bar by its height (property: bars of random size and place)', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 12 }), fc.integer({ min: 0, max: 60 }), fc.integer({ min: 0, max: 20 }), fc.integer({ min: 0, max: 30 }), (t, extra, x0, y0) => {
      const w = 100, h = 50, length = t + extra;
      const m = new Uint8Array(w * h);
      for (let y = y0; y < y0 + t; y++) m.fill(1, y * w + x0, y * w + x0 + length);
      expect(medianStrokeWidth(m, w, h, [0, 0, w, h])).toBe(t);
      // The box given clips nothing that lies inside it.
      expect(medianStrokeWidth(m, w, h, [x0, y0, x0 + length, y0 + t])).toBe(t);
    }));
  });
});
