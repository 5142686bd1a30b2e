import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildArapSystems } from '../../src/arap/buildArapSystems.ts';
import { precomputeArap } from '../../src/arap/precomputeArap.ts';
import { solveArap } from '../../src/arap/solveArap.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import type { TriMesh } from '../../src/types.ts';
import { drawingPath, loadPicture } from '../helpers/loadPicture.ts';
import { barMesh, signedAreas, starMesh } from './meshes.ts';
import { nearestVertex as nearestOf } from '../../src/math/nearestVertex.ts';

const star = starMesh(1500);

/** The vertex nearest to (x, y): how a caller snaps a handle inside a triangle. */
function nearestVertex(mesh: TriMesh, x: number, y: number): number {
  return nearestOf(mesh.vertices, x, y);
}

const starPins = Int32Array.from([[500, 500], [930, 500], [640, 920], [150, 750]].map(([x, y]) => nearestVertex(star, x, y)));

function restTargets(mesh: TriMesh, pins: Int32Array): Float64Array {
  const targets = new Float64Array(2 * pins.length);
  for (let k = 0; k < pins.length; k++) (targets[2 * k] = mesh.vertices[2 * pins[k]]), (targets[2 * k + 1] = mesh.vertices[2 * pins[k] + 1]);
  return targets;
}

function maxDifference(a: Float64Array, b: Float64Array): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

/** Rotates by `angle` about (cx, cy), then translates by (tx, ty): every point of `points`. */
function moveRigidly(points: Float64Array, angle: number, cx: number, cy: number, tx: number, ty: number): Float64Array {
  const out = new Float64Array(points.length);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  for (let i = 0; i < points.length; i += 2) {
    const x = points[i] - cx;
    const y = points[i + 1] - cy;
    out[i] = cx + c * x - s * y + tx;
    out[i + 1] = cy + s * x + c * y + ty;
  }
  return out;
}

describe('precomputeArap / solveArap', () => {
  it('returns the rest shape exactly when the pins do not move', () => {
    const bar = barMesh(30, 6, 10, 20, 40);
    for (const [mesh, pins] of [[star, starPins], [bar, Int32Array.of(0, 29, 150, 179)]] as const) {
      const result = solveArap(precomputeArap(mesh, pins), restTargets(mesh, pins));
      expect(maxDifference(result, mesh.vertices)).toBeLessThanOrEqual(1e-9);
    }
  });

  it('puts pinned vertices exactly on their targets and leaves no NaN', () => {
    const pre = precomputeArap(star, starPins);
    const targets = restTargets(star, starPins);
    targets[2] += 120;
    targets[3] -= 200;
    const result = solveArap(pre, targets);
    for (let k = 0; k < starPins.length; k++) {
      expect(result[2 * starPins[k]]).toBe(targets[2 * k]);
      expect(result[2 * starPins[k] + 1]).toBe(targets[2 * k + 1]);
    }
    expect(result.every(Number.isFinite)).toBe(true);
  });

  it('is invariant under rotation and translation: moving all pin targets rigidly moves the result the same way', () => {
    const pre = precomputeArap(star, starPins);
    const rest = restTargets(star, starPins);
    const coordinate = fc.double({ min: -300, max: 300, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(coordinate, { minLength: 8, maxLength: 8 }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        coordinate, coordinate, coordinate, coordinate,
        (offsets, angle, cx, cy, tx, ty) => {
          const targets = Float64Array.from(rest, (v, i) => v + offsets[i]);
          const base = solveArap(pre, targets);
          const moved = solveArap(pre, moveRigidly(targets, angle, 500 + cx, 500 + cy, tx, ty));
          expect(maxDifference(moved, moveRigidly(base, angle, 500 + cx, 500 + cy, tx, ty))).toBeLessThan(1e-6);
          const shifted = solveArap(pre, moveRigidly(targets, 0, 0, 0, tx, ty));
          expect(maxDifference(shifted, moveRigidly(base, 0, 0, 0, tx, ty))).toBeLessThan(1e-7); // roundoff on ~1000 px coordinates
        },
      ),
      { numRuns: 25 },
    );
  });

  it('bends a bar with one end pinned and the other dragged, without inverted triangles', () => {
    const cols = 41;
    const rows = 6;
    const bar = barMesh(cols, rows, 10, 100, 100);
    const left = Array.from({ length: rows }, (_, r) => r * cols);
    const right = Array.from({ length: rows }, (_, r) => r * cols + cols - 1);
    const pins = Int32Array.from([...left, ...right]);
    const pre = precomputeArap(bar, pins);
    const rest = signedAreas(bar.vertices, bar.triangles);
    for (const drop of [50, 150, 250]) {
      const targets = restTargets(bar, pins);
      for (let k = rows; k < 2 * rows; k++) targets[2 * k + 1] += drop; // drag the right end down
      const result = solveArap(pre, targets);
      const areas = signedAreas(result, bar.triangles);
      for (let t = 0; t < areas.length; t++) expect(Math.sign(areas[t])).toBe(Math.sign(rest[t]));
      // It bends: the middle of the bar sags between the two ends, and lengths are kept roughly.
      const middle = 2 * (2 * cols + 20);
      expect(result[middle + 1] - bar.vertices[middle + 1]).toBeGreaterThan(0.3 * drop);
      const topLength = Math.hypot(result[2 * (cols - 1)] - result[0], result[2 * (cols - 1) + 1] - result[1]);
      expect(topLength).toBeGreaterThan(0.9 * 400);
    }
  });

  it('follows the two-step minimisation: step 1 assembles the paper\'s E1 exactly', () => {
    // zᴴ·G·z from the complex assembly equals Σ |v2 − v0 − x01(v1 − v0) − y01·R90(v1 − v0)|² from the paper's formula.
    const mesh = barMesh(5, 4, 7, 3, 2);
    const n = mesh.vertices.length / 2;
    const free = Int32Array.from({ length: n }, (_, i) => i);
    const { similarity: g } = buildArapSystems(mesh.vertices, mesh.triangles, free, new Int32Array(n).fill(-1), n);
    const v = Float64Array.from(mesh.vertices, (x, i) => x + Math.sin(3 * i) * 4);
    let quadratic = 0;
    for (let j = 0; j < n; j++) {
      for (let p = g.columnStarts[j]; p < g.columnStarts[j + 1]; p++) {
        const i = g.rowIndices[p];
        // conj(z_i)·G_ij·z_j, counted twice (real part) off the diagonal
        const zr = v[2 * j] * g.values[p] - v[2 * j + 1] * g.imaginary[p];
        const zi = v[2 * j] * g.imaginary[p] + v[2 * j + 1] * g.values[p];
        const term = v[2 * i] * zr + v[2 * i + 1] * zi;
        quadratic += i === j ? term : 2 * term;
      }
    }
    let energy = 0;
    const rest = mesh.vertices;
    for (let t = 0; t < mesh.triangles.length; t += 3) {
      for (let c = 0; c < 3; c++) {
        const [a, b, d] = [mesh.triangles[t + c], mesh.triangles[t + ((c + 1) % 3)], mesh.triangles[t + ((c + 2) % 3)]];
        const ex = rest[2 * b] - rest[2 * a];
        const ey = rest[2 * b + 1] - rest[2 * a + 1];
        const e2 = ex * ex + ey * ey;
        const x01 = ((rest[2 * d] - rest[2 * a]) * ex + (rest[2 * d + 1] - rest[2 * a + 1]) * ey) / e2;
        const y01 = ((rest[2 * d] - rest[2 * a]) * -ey + (rest[2 * d + 1] - rest[2 * a + 1]) * ex) / e2;
        const fx = v[2 * b] - v[2 * a];
        const fy = v[2 * b + 1] - v[2 * a + 1];
        const px = v[2 * a] + x01 * fx + y01 * -fy;
        const py = v[2 * a + 1] + x01 * fy + y01 * fx;
        energy += (v[2 * d] - px) ** 2 + (v[2 * d + 1] - py) ** 2;
      }
    }
    expect(quadratic).toBeCloseTo(energy, 6);
  });

  it('returns the rest shape with no pin, translates it with one pin, and writes into `out`', () => {
    const bar = barMesh(6, 3, 10);
    expect(Array.from(solveArap(precomputeArap(bar, new Int32Array(0)), new Float64Array(0)))).toEqual(Array.from(bar.vertices));
    const moved = solveArap(precomputeArap(bar, Int32Array.of(4)), Float64Array.of(40 + 5, -3));
    expect(maxDifference(moved, moveRigidly(bar.vertices, 0, 0, 0, 5, -3))).toBe(0);
    const pre = precomputeArap(bar, Int32Array.of(0, 17));
    const out = new Float64Array(bar.vertices.length);
    expect(solveArap(pre, Float64Array.of(0, 0, 50, 30), out)).toBe(out);
  });

  it('rejects bad pins and under-pinned pieces with BAD_ARGUMENT', () => {
    const bar = barMesh(6, 3, 10);
    expect(() => precomputeArap(bar, Int32Array.of(0, 0))).toThrow(/pinned twice/);
    expect(() => precomputeArap(bar, Int32Array.of(0, 18))).toThrow(/names vertex 18/);
    const two = barMesh(6, 3, 10);
    const doubled: TriMesh = {
      vertices: Float64Array.from([...two.vertices, ...two.vertices.map((x, i) => (i % 2 ? x : x + 100))]),
      triangles: Uint32Array.from([...two.triangles, ...two.triangles.map((v) => v + 18)]),
      neighbors: new Int32Array(2 * two.triangles.length).fill(-1),
    };
    expect(() => precomputeArap(doubled, Int32Array.of(0, 17, 18))).toThrow(/has 1 pin\(s\)/);
    const pre = precomputeArap(bar, Int32Array.of(0, 17));
    expect(() => solveArap(pre, Float64Array.of(0, 0, 1))).toThrow(/expected 4 pin coordinates/);
    expect(() => solveArap(pre, Float64Array.of(0, 0, Number.NaN, 1))).toThrow(/not a finite point/);
  });

  it('deforms the paper\'s CDT of a shared drawing without NaN and returns it exactly at rest', async () => {
    const rig = buildRig(await loadPicture(drawingPath('char1', 'texture.png')));
    const mesh = rig.mesh;
    const n = mesh.vertices.length / 2;
    const pins = Int32Array.of(0, Math.floor(n / 3), Math.floor((2 * n) / 3));
    const pre = precomputeArap(mesh, pins);
    const rest = restTargets(mesh, pins);
    expect(maxDifference(solveArap(pre, rest), mesh.vertices)).toBeLessThanOrEqual(1e-9);
    rest[0] += 30;
    rest[1] -= 20;
    const result = solveArap(pre, rest);
    expect(result.every(Number.isFinite)).toBe(true);
  });
});
