// untangleTriangles: unfolds what ARAP folds in a jointed skin's bands, moving only the vertices it may.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { precomputeUntangling, untangleTriangles } from '../../src/skin/untangleTriangles.ts';
import { smoothOutFolds } from '../../src/skin/smoothOutFolds.ts';
import { vertexCorners } from '../../src/math/vertexCorners.ts';
import { HoneError } from '../../src/errors.ts';
import { foldedTriangles } from '../../src/export/foldedTriangles.ts';

/** A square grid of n × n cells of `size` px, each cut into two triangles; vertex (i, j) is j·(n + 1) + i. */
function grid(n: number, size: number) {
  const vertices = new Float64Array(2 * (n + 1) * (n + 1));
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) vertices.set([i * size, j * size], 2 * (j * (n + 1) + i));
  const triangles: number[] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i;
      triangles.push(a, a + 1, a + n + 2, a, a + n + 2, a + n + 1);
    }
  }
  return { vertices, triangles: Uint32Array.from(triangles) };
}

/** Triangles whose area changed sign or vanished (`foldedTriangles` with no crushing allowance). */
const foldedCount = (triangles: Uint32Array, rest: Float64Array, p: Float64Array) => foldedTriangles({ vertices: rest, triangles, neighbors: new Int32Array(0) }, p, Number.MIN_VALUE);

/**
 * Runs `unfold` on 200 random tangles of a 6 × 6 grid (every vertex jittered up to 15 px, a random half held) and
 * checks each: the count it returns is the folds left, never more than before, and no held vertex moved.
 * Returns the folds before and after, summed.
 */
function checkRandomTangles(unfold: (untangling: ReturnType<typeof precomputeUntangling>, posed: Float64Array) => number) {
  let before = 0;
  let after = 0;
  fc.assert(
    fc.property(
      fc.array(fc.tuple(fc.double({ min: -15, max: 15, noNaN: true }), fc.double({ min: -15, max: 15, noNaN: true })), { minLength: 49, maxLength: 49 }),
      fc.array(fc.boolean(), { minLength: 49, maxLength: 49 }),
      (jitter, held) => {
        const { vertices, triangles } = grid(6, 10);
        const movable = Uint8Array.from(held, (h) => (h ? 0 : 1));
        const posed = Float64Array.from(vertices);
        jitter.forEach(([dx, dy], v) => { posed[2 * v] += dx; posed[2 * v + 1] += dy; });
        const tangled = Float64Array.from(posed);
        const folds = foldedCount(triangles, vertices, posed);
        const left = unfold(precomputeUntangling(triangles, vertices, movable), posed);
        expect(left).toBe(foldedCount(triangles, vertices, posed));
        expect(left).toBeLessThanOrEqual(folds);
        for (let v = 0; v < 49; v++) {
          if (movable[v]) continue;
          expect(posed[2 * v]).toBe(tangled[2 * v]);
          expect(posed[2 * v + 1]).toBe(tangled[2 * v + 1]);
        }
        before += folds;
        after += left;
      },
    ),
    { numRuns: 200 },
  );
  return { before, after };
}

describe('vertexCorners', () => {
  it('lists each vertex\'s triangle slots, every slot once', () => {
    const { vertices, triangles } = grid(3, 10);
    const { starts, corners } = vertexCorners(triangles, vertices.length >> 1);
    expect(starts[starts.length - 1]).toBe(triangles.length);
    const seen = new Set<number>();
    for (let v = 0; v < vertices.length >> 1; v++) {
      for (let k = starts[v]; k < starts[v + 1]; k++) {
        expect(triangles[corners[k]]).toBe(v);
        seen.add(corners[k]);
      }
    }
    expect(seen.size).toBe(triangles.length);
  });
});

describe('untangleTriangles', () => {
  it('puts a vertex pushed out of its ring back at the nearest point that keeps every floor (the shrunk kernel\'s edge)', () => {
    // A 2 × 2 grid of 10 px cells: the centre vertex 4's ring is the square 0..20 and its triangles' doubled rest
    // areas are 100, so at 5 % the floor is 5, which a 10 px ring edge gives 0.5 px from it. Pushed to (27, 13),
    // the nearest point 0.5 px inside every ring edge is (19.5, 13).
    const { vertices, triangles } = grid(2, 10);
    const movable = new Uint8Array(9);
    movable[4] = 1;
    const untangling = precomputeUntangling(triangles, vertices, movable);
    const posed = Float64Array.from(vertices);
    posed.set([27, 13], 8);
    expect(foldedCount(triangles, vertices, posed)).toBeGreaterThan(0);
    expect(untangleTriangles(untangling, posed)).toBe(0);
    expect(foldedCount(triangles, vertices, posed)).toBe(0);
    // Only vertex 4 moved.
    for (let i = 0; i < posed.length; i++) if (i >> 1 !== 4) expect(posed[i]).toBe(vertices[i]);
    // Every triangle around it keeps at least its floor, and one of them exactly (it stopped at the edge).
    const areas: number[] = [];
    for (let t = 0; t < triangles.length; t += 3) {
      if (![triangles[t], triangles[t + 1], triangles[t + 2]].includes(4)) continue;
      const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
      areas.push((posed[2 * b] - posed[2 * a]) * (posed[2 * c + 1] - posed[2 * a + 1]) - (posed[2 * b + 1] - posed[2 * a + 1]) * (posed[2 * c] - posed[2 * a]));
    }
    expect(Math.min(...areas)).toBeCloseTo(5, 6);
    expect(posed[8]).toBeCloseTo(19.5, 9);
    expect(posed[9]).toBeCloseTo(13, 9);
  });

  it('moves nothing that may not move, and reports the folds it could not undo', () => {
    const { vertices, triangles } = grid(2, 10);
    const untangling = precomputeUntangling(triangles, vertices, new Uint8Array(9));
    const posed = Float64Array.from(vertices);
    posed.set([27, 13], 8);
    const before = Float64Array.from(posed);
    const folds = foldedCount(triangles, vertices, posed);
    expect(untangleTriangles(untangling, posed)).toBe(folds);
    expect(Array.from(posed)).toEqual(Array.from(before));
  });

  it('leaves a mesh with no fold bit for bit as it was', () => {
    const { vertices, triangles } = grid(4, 10);
    const untangling = precomputeUntangling(triangles, vertices, new Uint8Array(25).fill(1));
    const posed = vertices.map((q, i) => q * 1.3 + (i % 2 ? 2 : -1) * Math.sin(q));
    const before = Float64Array.from(posed);
    expect(untangleTriangles(untangling, posed)).toBe(0);
    expect(Array.from(posed)).toEqual(Array.from(before));
  });

  it('property: on a randomly tangled grid, the folds never grow, the held vertices never move, and most folds go', () => {
    const { before, after } = checkRandomTangles((untangling, posed) => untangleTriangles(untangling, posed));
    console.log(`random tangled grids: ${before} folded triangles, ${after} left`);
    expect(after).toBeLessThan(before / 2);
  });

  it('holds still what it is told to hold this time, as if it were not movable', () => {
    const { vertices, triangles } = grid(2, 10);
    const untangling = precomputeUntangling(triangles, vertices, new Uint8Array(9).fill(1));
    const posed = Float64Array.from(vertices);
    posed.set([27, 13], 8);
    const held = new Uint8Array(9);
    held[4] = 1;
    const before = Float64Array.from(posed);
    // Vertex 4 is the only one whose move would unfold its ring; held, the others cannot move it back.
    const left = untangleTriangles(untangling, posed, held);
    expect(posed[8]).toBe(27);
    expect(posed[9]).toBe(13);
    expect(left).toBe(foldedCount(triangles, vertices, posed));
    expect(left).toBeLessThanOrEqual(foldedCount(triangles, vertices, before));
  });

  it('refuses flags for the wrong vertex count, a missing vertex and a floor outside (0, 1)', () => {
    const { vertices, triangles } = grid(1, 10);
    const code = (f: () => unknown) => { try { f(); } catch (e) { return e instanceof HoneError ? e.code : 'other'; } return 'none'; };
    expect(code(() => precomputeUntangling(triangles, vertices, new Uint8Array(3)))).toBe('BAD_ARGUMENT');
    expect(code(() => precomputeUntangling(Uint32Array.of(0, 1, 9), vertices, new Uint8Array(4)))).toBe('BAD_ARGUMENT');
    expect(code(() => precomputeUntangling(triangles, vertices, new Uint8Array(4), 0))).toBe('BAD_ARGUMENT');
    expect(code(() => precomputeUntangling(triangles, vertices, new Uint8Array(4), 1))).toBe('BAD_ARGUMENT');
  });
});

/** A grid of n × n cells of 10 px whose interior vertices are mirrored left to right (x → 10·n − x), the border held. */
function mirroredGrid(n: number) {
  const { vertices, triangles } = grid(n, 10);
  const movable = new Uint8Array((n + 1) * (n + 1));
  const posed = Float64Array.from(vertices);
  for (let j = 1; j < n; j++) {
    for (let i = 1; i < n; i++) {
      const v = j * (n + 1) + i;
      movable[v] = 1;
      posed[2 * v] = 10 * n - posed[2 * v];
    }
  }
  return { vertices, triangles, movable, posed };
}

describe('smoothOutFolds', () => {
  it('unfolds a grid whose whole interior is mirrored, a tangle no one vertex\'s move undoes (the local moves alone left 4 of its 40 folds)', () => {
    const { vertices, triangles, movable, posed } = mirroredGrid(6);
    expect(foldedCount(triangles, vertices, posed)).toBe(40);
    const alone = Float64Array.from(posed);
    expect(smoothOutFolds(precomputeUntangling(triangles, vertices, movable), alone)).toBe(0);
    expect(foldedCount(triangles, vertices, alone)).toBe(0);
    expect(untangleTriangles(precomputeUntangling(triangles, vertices, movable), posed)).toBe(0);
    expect(foldedCount(triangles, vertices, posed)).toBe(0);
    // The border never moved, and every vertex stays inside it.
    for (let v = 0; v < 49; v++) {
      if (!movable[v]) expect([posed[2 * v], posed[2 * v + 1]]).toEqual([vertices[2 * v], vertices[2 * v + 1]]);
      expect(Math.min(posed[2 * v], posed[2 * v + 1])).toBeGreaterThanOrEqual(0);
      expect(Math.max(posed[2 * v], posed[2 * v + 1])).toBeLessThanOrEqual(60);
    }
  });

  it('leaves a mesh with no fold bit for bit as it was, and moves no held vertex', () => {
    const { vertices, triangles } = grid(4, 10);
    const untangling = precomputeUntangling(triangles, vertices, new Uint8Array(25).fill(1));
    const posed = vertices.map((q, i) => q * 1.3 + (i % 2 ? 2 : -1) * Math.sin(q));
    const before = Float64Array.from(posed);
    expect(smoothOutFolds(untangling, posed)).toBe(0);
    expect(Array.from(posed)).toEqual(Array.from(before));
    const mirrored = mirroredGrid(6);
    const held = new Uint8Array(49);
    for (let v = 0; v < 49; v += 3) held[v] = 1;
    const tangled = Float64Array.from(mirrored.posed);
    const left = smoothOutFolds(precomputeUntangling(mirrored.triangles, mirrored.vertices, mirrored.movable), mirrored.posed, held);
    expect(left).toBe(foldedCount(mirrored.triangles, mirrored.vertices, mirrored.posed));
    expect(left).toBeLessThan(40);
    for (let v = 0; v < 49; v += 3) expect([mirrored.posed[2 * v], mirrored.posed[2 * v + 1]]).toEqual([tangled[2 * v], tangled[2 * v + 1]]);
  });

  it('property: on a randomly tangled grid, its folds never grow and its held vertices never move', () => {
    const { before, after } = checkRandomTangles(smoothOutFolds);
    console.log(`random tangled grids, smoothOutFolds alone: ${before} folded triangles, ${after} left`);
    expect(after).toBeLessThan(before / 2);
  });
});
