import { HoneError } from '../errors.ts';
import { solveLDLTPair } from '../solve/solveLDLTPair.ts';
import { solveLDLTHermitian } from '../solve/solveLDLTHermitian.ts';
import type { ArapPrecomputation } from './ArapPrecomputation.ts';

/**
 * One frame of ARAP shape manipulation (Igarashi, Moscovich & Hughes 2005): moves the pins to their targets
 * and returns the deformed vertices.
 *
 * Closed form, no iteration (so no convergence tolerance and no warm start are needed): step 1 solves the
 * factored similarity system once (one complex forward and back substitution); step 2a fits a rotation to
 * each triangle of step 1's result (the paper fits a similarity, then rescales it to rest size; the best
 * similarity's rotation part is exactly the 2D Procrustes rotation computed here); step 2b solves the
 * factored edge Laplacian for x and y (one pass over L for both). Everything is solved for displacements from rest, so pins at
 * their rest positions return the rest shape bit for bit.
 *
 * @param pre From `precomputeArap` for this mesh and these pins (its scratch arrays are overwritten).
 * @param pinPositions Targets `[x0, y0, x1, y1, ...]` in image pixels, one per pin, in `pre.pinnedVertices` order.
 * @param out Optional result of `2 · vertexCount` (no allocation when given).
 * @returns Deformed vertices `[x0, y0, ...]`, image pixels; pinned vertices exactly at their targets.
 * @throws HoneError `BAD_ARGUMENT` when `pinPositions` or `out` has the wrong length; `BAD_COORDINATES` for a non-finite target.
 * @example const frame = solveArap(pre, Float64Array.of(10, 20, 300, 40), frame);
 */
export function solveArap(pre: ArapPrecomputation, pinPositions: Float64Array, out?: Float64Array): Float64Array {
  const n = pre.vertexCount;
  const pins = pre.pinnedVertices;
  const result = out ?? new Float64Array(2 * n);
  if (pinPositions.length !== 2 * pins.length || result.length !== 2 * n) {
    throw new HoneError('BAD_ARGUMENT', `expected ${2 * pins.length} pin coordinates and an output of ${2 * n}, got ${pinPositions.length} and ${result.length}`);
  }
  for (let i = 0; i < pinPositions.length; i++) {
    if (!Number.isFinite(pinPositions[i])) throw new HoneError('BAD_COORDINATES', `pin ${i >> 1} target is not a finite point`);
  }
  const { rest, displacement } = pre;
  displacement.fill(0);
  for (let k = 0; k < pins.length; k++) {
    displacement[2 * pins[k]] = pinPositions[2 * k] - rest[2 * pins[k]];
    displacement[2 * pins[k] + 1] = pinPositions[2 * k + 1] - rest[2 * pins[k] + 1];
  }
  if (pins.length === 1) translateAll(pre, displacement[2 * pins[0]], displacement[2 * pins[0] + 1]);
  else if (pre.similarityFactor && pre.rigidFactor) {
    similarityStep(pre);
    fitRotations(pre);
    rigidStep(pre);
  }
  for (let i = 0; i < 2 * n; i++) result[i] = rest[i] + displacement[i];
  return result;
}

/** With one pin, both steps' minimum is the rest shape carried along: every used vertex moves by the pin's displacement. */
function translateAll(pre: ArapPrecomputation, dx: number, dy: number): void {
  const { freeIndex, displacement } = pre;
  for (let v = 0; v < pre.vertexCount; v++) {
    if (freeIndex[v] < 0) continue;
    displacement[2 * v] = dx;
    displacement[2 * v + 1] = dy;
  }
}

/** Step 1: G_ff·δf = −G_fp·δp in complex numbers (δ = δx + i·δy); writes δf into `displacement`. */
function similarityStep(pre: ArapPrecomputation): void {
  const { similarityCoupling: c, similarityRhs: rhs, displacement, pinnedVertices: pins, freeIndex } = pre;
  rhs.fill(0);
  for (let t = 0; t < c.free.length; t++) {
    const r = 2 * c.free[t];
    const v = pins[c.pin[t]];
    const qx = displacement[2 * v];
    const qy = displacement[2 * v + 1];
    rhs[r] -= c.real[t] * qx - c.imaginary[t] * qy;
    rhs[r + 1] -= c.real[t] * qy + c.imaginary[t] * qx;
  }
  solveLDLTHermitian(pre.similarityFactor!, rhs, rhs);
  for (let v = 0; v < pre.vertexCount; v++) {
    const f = freeIndex[v];
    if (f < 0) continue;
    displacement[2 * v] = rhs[2 * f];
    displacement[2 * v + 1] = rhs[2 * f + 1];
  }
}

/**
 * Step 2a: the rotation that best maps each rest triangle onto its step-1 image (2D Procrustes on centred
 * corners: angle of (Σ p·q, Σ p×q)). Written with q = p + δ so that δ = 0 gives exactly the identity.
 */
function fitRotations(pre: ArapPrecomputation): void {
  const { triangles, restCentred: p, restSpread, displacement: d, rotations } = pre;
  const count = restSpread.length;
  for (let t = 0; t < count; t++) {
    let dot = restSpread[t];
    let cross = 0;
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * t + k];
      const px = p[6 * t + 2 * k];
      const py = p[6 * t + 2 * k + 1];
      dot += px * d[2 * v] + py * d[2 * v + 1];
      cross += px * d[2 * v + 1] - py * d[2 * v];
    }
    const r = Math.sqrt(dot * dot + cross * cross); // not Math.hypot: several times slower in V8, and no overflow is possible here
    rotations[2 * t] = r > 0 ? dot / r : 1;
    rotations[2 * t + 1] = r > 0 ? cross / r : 0;
  }
}

/**
 * Step 2b: H_ff·δf = b − H_fp·δp for x and y, where b gathers each triangle edge's (R − I)·(rest edge):
 * minimising Σ |(δj − δi) − (R − I)(pj − pi)|² is the paper's E2 written for displacements.
 */
function rigidStep(pre: ArapPrecomputation): void {
  const { triangles, restCentred: p, rotations, freeIndex, rigidRhs: b, displacement, pinnedVertices: pins } = pre;
  b.fill(0);
  const count = rotations.length >> 1;
  for (let t = 0; t < count; t++) {
    const cm1 = rotations[2 * t] - 1;
    const s = rotations[2 * t + 1];
    for (let k = 0; k < 3; k++) {
      const l = k === 2 ? 0 : k + 1; // edge from corner k to corner l
      const ex = p[6 * t + 2 * l] - p[6 * t + 2 * k];
      const ey = p[6 * t + 2 * l + 1] - p[6 * t + 2 * k + 1];
      const dx = cm1 * ex - s * ey;
      const dy = s * ex + cm1 * ey;
      const fi = freeIndex[triangles[3 * t + k]];
      const fj = freeIndex[triangles[3 * t + l]];
      if (fi >= 0) {
        b[2 * fi] -= dx;
        b[2 * fi + 1] -= dy;
      }
      if (fj >= 0) {
        b[2 * fj] += dx;
        b[2 * fj + 1] += dy;
      }
    }
  }
  const c = pre.rigidCoupling;
  for (let t = 0; t < c.free.length; t++) {
    const v = pins[c.pin[t]];
    b[2 * c.free[t]] -= c.real[t] * displacement[2 * v];
    b[2 * c.free[t] + 1] -= c.real[t] * displacement[2 * v + 1];
  }
  solveLDLTPair(pre.rigidFactor!, b, b); // x and y in one pass over L
  for (let v = 0; v < pre.vertexCount; v++) {
    const f = freeIndex[v];
    if (f < 0) continue;
    displacement[2 * v] = b[2 * f];
    displacement[2 * v + 1] = b[2 * f + 1];
  }
}
