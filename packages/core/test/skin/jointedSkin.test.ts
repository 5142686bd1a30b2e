// The jointed skin: part cores pinned to their bones, seam bands bent by ARAP (precomputeJointedSkin, poseJointedSkin).
import { describe, it, expect, beforeAll } from 'vitest';
import fc from 'fast-check';
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { skinVertices } from '../../src/skin/skinVertices.ts';
import { labelBoneRegions } from '../../src/skin/labelBoneRegions.ts';
import { precomputeJointedSkin, type JointedSkin } from '../../src/skin/precomputeJointedSkin.ts';
import { poseJointedSkin, solveJointedSeams } from '../../src/skin/poseJointedSkin.ts';
import { findSeamBands } from '../../src/skin/findSeamBands.ts';
import { sculptJointedRest } from '../../src/skin/sculptJointedRest.ts';
import { partWeights } from '../../src/skin/partWeights.ts';
import { characterNames, loadCharacter, type Character } from './characters.ts';
import { follow, limbBones, distanceToContour } from './follow.ts';
import FlatQueue from 'flatqueue';
import { vertexAdjacency } from '../../src/math/vertexAdjacency.ts';
import { spreadEdgeDistances } from '../../src/math/spreadEdgeDistances.ts';

/** Triangles whose posed signed area is not positive (the mesh's rest orientation). */
function invertedCount(triangles: Uint32Array, p: Float64Array): number {
  let count = 0;
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    if (!((p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]) - (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1]) > 0)) count++;
  }
  return count;
}

/** The paper's rigid parts as weights: each vertex with the bone of its CDT triangle's pick region. */
function rigidWeights(c: Character) {
  const labels = labelBoneRegions(c.rig.mesh, c.rig.skeleton, c.hierarchy);
  return partWeights(Int32Array.from(c.mesh.cdtTriangle, (t) => labels[t]), c.hierarchy.boneHead.length);
}

/** Expects every pinned vertex of the skin, from `rest`, where its part's transform takes it (1e-9 px). */
function expectPinsOnBones(skin: JointedSkin, rest: Float64Array, transforms: Float64Array, posed: Float64Array): void {
  for (const v of skin.pins) {
    const m = 6 * (skin.labels[v] >= 0 ? skin.labels[v] : skin.boneCount);
    const [x, y] = [rest[2 * v], rest[2 * v + 1]];
    expect(Math.abs(posed[2 * v] - (transforms[m] * x + transforms[m + 2] * y + transforms[m + 4]))).toBeLessThan(1e-9);
    expect(Math.abs(posed[2 * v + 1] - (transforms[m + 1] * x + transforms[m + 3] * y + transforms[m + 5]))).toBeLessThan(1e-9);
  }
}

/**
 * The mean share of bone k's 90° turn taken by its limb ends (the vertices of k's part or below within the local
 * half-width of an end joint below k), the angle measured about k's pivot: `follow`'s end share, for any posed mesh.
 */
function endShare(c: Character & { jointed: JointedSkin }, k: number, posed: Float64Array): number {
  const h = c.hierarchy;
  const { joints, jointKinds } = c.rig.skeleton;
  const rest = c.mesh.vertices;
  const below = (l: number) => { for (let q = l; q >= 0; q = h.boneParent[q]) if (q === k) return true; return false; };
  const ends: number[] = [];
  for (let b = 0; b < h.boneHead.length; b++) if (below(b) && jointKinds[h.boneTail[b]] === 0) ends.push(h.boneTail[b]);
  const [px, py] = [joints[2 * h.boneHead[k]], joints[2 * h.boneHead[k] + 1]];
  let sum = 0;
  let count = 0;
  for (let v = 0; v < rest.length >> 1; v++) {
    if (!below(c.jointed.labels[v])) continue;
    const [x, y] = [rest[2 * v], rest[2 * v + 1]];
    const near = ends.some((e) => Math.hypot(x - joints[2 * e], y - joints[2 * e + 1]) <= Math.max(distanceToContour(c.rig.polygon.points, joints[2 * e], joints[2 * e + 1]), 2 * c.mesh.spacing));
    if (!near) continue;
    const [qx, qy] = [posed[2 * v] - px, posed[2 * v + 1] - py];
    sum += Math.atan2((x - px) * qy - (y - py) * qx, (x - px) * qx + (y - py) * qy) / (Math.PI / 2);
    count++;
  }
  return count > 0 ? sum / count : 0;
}

/** Whether a part label lies in bone k's subtree (k's part or below). */
function insideBone(c: Character, k: number): (label: number) => boolean {
  return (label) => { for (let q = label; q >= 0; q = c.hierarchy.boneParent[q]) if (q === k) return true; return false; };
}

/**
 * Per vertex, its distance along mesh edges (pixels) from bone k's hinge seam (the vertices with a neighbour on the other
 * side of `inside`), and that seam's band reach as `findSeamBands` sets it by default (1.5 half-widths, at least 2 spacings).
 */
function seamDistance(c: Character & { jointed: JointedSkin }, inside: (label: number) => boolean): { distance: Float64Array; reach: number } {
  const { vertices, triangles, spacing } = c.mesh;
  const n = vertices.length >> 1;
  const { starts, others } = vertexAdjacency(triangles, n);
  const { labels } = c.jointed;
  const distance = new Float64Array(n).fill(Infinity);
  const queue = new FlatQueue<number>();
  const seam: number[] = [];
  for (let v = 0; v < n; v++) {
    for (let p = starts[v]; p < starts[v + 1]; p++) {
      if (inside(labels[v]) === inside(labels[others[p]])) continue;
      distance[v] = 0;
      queue.push(v, 0);
      if (inside(labels[v])) seam.push(v);
      break;
    }
  }
  let span = 0;
  for (const a of seam) for (const b of seam) span = Math.max(span, Math.hypot(vertices[2 * a] - vertices[2 * b], vertices[2 * a + 1] - vertices[2 * b + 1]));
  spreadEdgeDistances(vertices, starts, others, distance, queue);
  return { distance, reach: Math.max(2 * spacing, (1.5 * span) / 2) };
}

/** The skin's ARAP solve alone, before `poseJointedSkin` untangles it. */
const arapAlone = (skin: JointedSkin, transforms: Float64Array) => solveJointedSeams(skin, transforms);

function turned(c: Character, k: number, angle: number) {
  const angles = new Float64Array(c.hierarchy.boneHead.length);
  angles[k] = angle;
  return poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles });
}

describe('jointed skin on every shared character', () => {
  const characters = new Map<string, Character & { jointed: JointedSkin }>();
  beforeAll(async () => {
    for (const name of characterNames) {
      const c = await loadCharacter(name);
      characters.set(name, { ...c, jointed: precomputeJointedSkin(c.mesh, c.rig.mesh, c.rig.skeleton, c.hierarchy) });
    }
  }, 120_000);

  it('returns the rest shape exactly at rest, and every part keeps pinned vertices', () => {
    for (const c of characters.values()) {
      const rest = poseJointedSkin(c.jointed, poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles: new Float64Array(c.hierarchy.boneHead.length) }).transforms);
      expect(Array.from(rest), c.name).toEqual(Array.from(c.mesh.vertices));
      const pinnedParts = new Set(Array.from(c.jointed.pins, (v) => c.jointed.labels[v]));
      const parts = new Set(c.jointed.labels);
      expect([...parts].filter((l) => !pinnedParts.has(l)), c.name).toEqual([]);
    }
  });

  it('property: in any compound pose, every pinned vertex lands exactly where its bone takes it (limb ends follow their bones, unlike the smooth skin), and few triangles fold (printed)', () => {
    const names = [...characters.keys()];
    const folds = { poses: 0, arap: 0, arapPoses: 0, left: 0, leftPoses: 0 };
    fc.assert(
      fc.property(fc.constantFrom(...names), fc.array(fc.double({ min: -Math.PI / 2, max: Math.PI / 2, noNaN: true }), { minLength: 40, maxLength: 40 }), (name, turns) => {
        const c = characters.get(name)!;
        const B = c.hierarchy.boneHead.length;
        const angles = Float64Array.from({ length: B }, (_, k) => turns[k % turns.length]);
        const { transforms } = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles });
        const posed = poseJointedSkin(c.jointed, transforms);
        expectPinsOnBones(c.jointed, c.mesh.vertices, transforms, posed);
        const arap = invertedCount(c.mesh.triangles, arapAlone(c.jointed, transforms));
        const left = invertedCount(c.mesh.triangles, posed);
        folds.poses++;
        folds.arap += arap;
        folds.arapPoses += arap > 0 ? 1 : 0;
        folds.left += left;
        folds.leftPoses += left > 0 ? 1 : 0;
      }),
      { numRuns: 40 },
    );
    console.log(`random compound poses (every bone within ±90°): ${folds.poses} poses; ARAP alone folds ${folds.arap} triangles in ${folds.arapPoses}, untangled ${folds.left} in ${folds.leftPoses}`);
    // Measured in 9 runs: 0 to 2 left of ARAP's 113 to 302; with the local moves alone (before smoothOutFolds) 39 of
    // 192 and 15 of 101. What is left lies where pinned part cores box a band in. Over 240 seeded poses with every
    // bone uniform in ±90° (bench/jointedFolds.report.ts): 58 left in 21 poses (450 in 115 before); in ±45°, 16 in
    // 14 poses (90 in 32), most of them slivers.
    expect(folds.left).toBeLessThanOrEqual(Math.max(10, folds.arap / 10));
  });

  it('each bone alone at ±45° and ±90°: the limb follows its bone and folds far fewer triangles than the paper\'s rigid parts (printed)', () => {
    const lines: string[] = [];
    let jointedFolds = 0;
    let rigidFolds = 0;
    let followed = 0;
    let limbs = 0;
    let smoothFollowed = 0;
    for (const c of characters.values()) {
      const rigid = rigidWeights(c);
      const B = c.hierarchy.boneHead.length;
      let own = 0;
      let ownRigid = 0;
      for (const angle of [Math.PI / 4, -Math.PI / 4, Math.PI / 2, -Math.PI / 2]) {
        for (let k = 0; k < B; k++) {
          const { transforms } = turned(c, k, angle);
          own += invertedCount(c.mesh.triangles, poseJointedSkin(c.jointed, transforms));
          ownRigid += invertedCount(c.mesh.triangles, skinVertices(c.mesh.vertices, rigid, transforms));
        }
      }
      // A limb's end (hand, foot, head) follows when the vertex nearest its end joint is where its bone takes it (within 1 px).
      for (const k of limbBones(c)) {
        limbs++;
        const { transforms } = turned(c, k, Math.PI / 2);
        if (endShare(c, k, poseJointedSkin(c.jointed, transforms)) >= 0.9) followed++;
        if (follow(c, k).endShare >= 0.9) smoothFollowed++;
      }
      jointedFolds += own;
      rigidFolds += ownRigid;
      lines.push(`${c.name} ${own}/${ownRigid}`);
    }
    console.log(`single bones at ±45° and ±90°: folded triangles, jointed / rigid: ${jointedFolds} / ${rigidFolds} (${lines.join(', ')}); limb ends (hand, foot, head) taking 90 % of a 90° turn of their limb's first bone: jointed ${followed} of ${limbs}, smooth ${smoothFollowed}`);
    // Measured: 63 of 63 (smooth 19); folds 8 against 5,634 (1,376 before any untangling, 207 with its local moves
    // alone, before `smoothOutFolds`). 3 of the 8 have all three corners pinned: no band solve can unfold them.
    expect(followed).toBe(limbs);
    expect(jointedFolds).toBeLessThan(rigidFolds / 200);
  });

  it('every limb at ±90°: no triangle folds: the untangling moves only band vertices and unfolds every fold ARAP leaves (printed)', () => {
    let turns = 0;
    let arapTurns = 0;
    let untangledTurns = 0;
    let arapFolds = 0;
    let untangledFolds = 0;
    for (const c of characters.values()) {
      for (const k of limbBones(c)) {
        for (const angle of [Math.PI / 2, -Math.PI / 2]) {
          const { transforms } = turned(c, k, angle);
          const alone = arapAlone(c.jointed, transforms);
          const posed = poseJointedSkin(c.jointed, transforms);
          for (let v = 0; v < c.jointed.labels.length; v++) {
            if (c.jointed.bands[v]) continue;
            expect(posed[2 * v], `${c.name} bone ${k} vertex ${v}`).toBe(alone[2 * v]);
            expect(posed[2 * v + 1]).toBe(alone[2 * v + 1]);
          }
          const before = invertedCount(c.mesh.triangles, alone);
          const after = invertedCount(c.mesh.triangles, posed);
          expect(after, `${c.name} bone ${k}`).toBeLessThanOrEqual(before);
          turns++;
          arapFolds += before;
          untangledFolds += after;
          if (before > 0) arapTurns++;
          if (after > 0) untangledTurns++;
        }
      }
    }
    console.log(`every limb at ±90°: ${turns} turns; ARAP alone folds ${arapFolds} triangles in ${arapTurns} turns, untangled ${untangledFolds} in ${untangledTurns}`);
    // Measured: 615 in 102 of 126 turns, then none (82 in 26 turns with the local moves alone, before
    // `smoothOutFolds`): at ±90° no limb's turn folds a triangle.
    expect(arapFolds).toBeGreaterThan(0);
    expect(untangledFolds).toBe(0);
  });

  it('every limb turned by every 15° within ±90°: what ARAP folds is unfolded but for a few slivers (printed)', () => {
    let turns = 0;
    let arapFolds = 0;
    let left = 0;
    let largest = 0;
    for (const c of characters.values()) {
      const t = c.mesh.triangles;
      const rest = c.mesh.vertices;
      const doubled = (q: Float64Array, i: number) => (q[2 * t[i + 1]] - q[2 * t[i]]) * (q[2 * t[i + 2] + 1] - q[2 * t[i] + 1]) - (q[2 * t[i + 1] + 1] - q[2 * t[i] + 1]) * (q[2 * t[i + 2]] - q[2 * t[i]]);
      for (const k of limbBones(c)) {
        for (let degrees = -90; degrees <= 90; degrees += 15) {
          if (degrees === 0) continue;
          const { transforms } = turned(c, k, (degrees * Math.PI) / 180);
          arapFolds += invertedCount(t, arapAlone(c.jointed, transforms));
          const posed = poseJointedSkin(c.jointed, transforms);
          for (let i = 0; i < t.length; i += 3) {
            const share = doubled(posed, i) / doubled(rest, i);
            if (share > 0) continue;
            left++;
            largest = Math.max(largest, -share);
          }
          turns++;
        }
      }
    }
    console.log(`every limb every 15° within ±90°: ${turns} turns; ARAP alone folds ${arapFolds} triangles, untangled ${left} (the largest flipped to ${(100 * largest).toFixed(1)} % of its rest area)`);
    // Measured: 1,533 folded by ARAP, 3 left (slivers: flipped to at most 4.7 % of their rest area); with the local moves alone
    // (before smoothOutFolds) 202 in 64 of the 756 turns, 194 of them flipped to more than 10 % of their area.
    expect(arapFolds).toBeGreaterThan(1000);
    expect(left).toBeLessThanOrEqual(10);
    expect(largest).toBeLessThan(0.1);
  });

  it('every limb at ±90°: what moves beyond the blend band at the limb\'s joint (twice its band\'s reach from the seam), jointed against smooth (printed)', () => {
    let turns = 0;
    let jointedOver = 0;
    let smoothOver = 0;
    let worst = 0;
    for (const c of characters.values()) {
      for (const k of limbBones(c)) {
        const inside = insideBone(c, k);
        const { distance, reach } = seamDistance(c, inside);
        for (const angle of [Math.PI / 2, -Math.PI / 2]) {
          const { transforms } = turned(c, k, angle);
          const moves = (posed: Float64Array) => {
            let most = 0;
            for (let v = 0; v < distance.length; v++) {
              if (inside(c.jointed.labels[v]) || distance[v] <= 2 * reach) continue;
              most = Math.max(most, Math.hypot(posed[2 * v] - c.mesh.vertices[2 * v], posed[2 * v + 1] - c.mesh.vertices[2 * v + 1]));
            }
            return most;
          };
          const jointed = moves(poseJointedSkin(c.jointed, transforms));
          const smooth = moves(skinVertices(c.mesh.vertices, c.weights, transforms));
          turns++;
          if (jointed > 2) jointedOver++;
          if (smooth > 2) smoothOver++;
          worst = Math.max(worst, jointed);
        }
      }
    }
    console.log(`every limb at ±90°, beyond its joint's blend band: the jointed skin moves a point over 2 px in ${jointedOver} of ${turns} turns (at most ${worst.toFixed(1)} px), the smooth skin in ${smoothOver}`);
    // The bound: 2 px outside the limb and a blend band at its joint. The smooth skin meets it in every turn.
    // The jointed skin's wide bands, which keep its folds down, run into the next joint's band, and ARAP bent that one
    // too: 22 of 126 turns, up to 15.6 px, before `settleStillSeams` put band vertices far from every bent seam back on
    // their parts (now none; the folds went from 79 to 82). Bands kept apart instead (each joint's band pinned where it
    // meets another's) moved nothing there either, but folded 495 triangles in 100 turns (one-off).
    expect(smoothOver).toBe(0);
    expect(jointedOver).toBe(0);
  });

  it('nothing outside the turned part and its seam bands moves', () => {
    for (const c of characters.values()) {
      const h = c.hierarchy;
      for (const k of limbBones(c)) {
        const { transforms } = turned(c, k, Math.PI / 2);
        const posed = poseJointedSkin(c.jointed, transforms);
        const inside = (l: number) => { for (let q = l; q >= 0; q = h.boneParent[q]) if (q === k) return true; return false; };
        for (let v = 0; v < c.jointed.labels.length; v++) {
          if (c.jointed.bands[v] || inside(c.jointed.labels[v])) continue;
          expect(posed[2 * v], `${c.name} bone ${k} vertex ${v}`).toBe(c.mesh.vertices[2 * v]);
          expect(posed[2 * v + 1]).toBe(c.mesh.vertices[2 * v + 1]);
        }
      }
    }
  });

  it('an ARAP edit kept: the sculpted rest maps back onto the edited shape exactly, and a later turn carries a pinned vertex\'s sculpt rigidly with its part', () => {
    for (const name of ['char2', 'bunny1_stand', 'player_stand']) {
      const c = characters.get(name)!;
      const B = c.hierarchy.boneHead.length;
      const angles = Float64Array.from({ length: B }, (_, k) => 0.3 * Math.sin(k + 1));
      const t0 = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles }).transforms;
      const shown = poseJointedSkin(c.jointed, t0);
      // The user's edit: a smooth bulge added to what was shown.
      const shape = shown.map((q, i) => q + (i % 2 ? 3 : -2) * Math.sin(shown[i - (i % 2)] / 40));
      const rest = sculptJointedRest(c.jointed, t0, shape);
      const again = poseJointedSkin(c.jointed, t0, undefined, rest);
      for (let i = 0; i < shape.length; i++) expect(Math.abs(again[i] - shape[i]), `${name} ${i}`).toBeLessThan(1e-9);
      const k = limbBones(c)[0];
      const later = Float64Array.from(angles);
      later[k] += 0.5;
      const t1 = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles: later }).transforms;
      expectPinsOnBones(c.jointed, rest, t1, poseJointedSkin(c.jointed, t1, undefined, rest));
    }
  });

  // Counterexample met: once poseJointedSkin untangled its folds, sculptJointedRest still inverted against the
  // untangled pose while the sculpt is added before untangling, so in a pose ARAP folds the edit came back moved.
  it('an ARAP edit made in a pose whose seams ARAP folds (and the untangling unfolds) maps back exactly', () => {
    let checked = 0;
    for (const c of characters.values()) {
      for (const k of limbBones(c)) {
        const { transforms } = turned(c, k, Math.PI / 2);
        if (invertedCount(c.mesh.triangles, arapAlone(c.jointed, transforms)) === 0) continue;
        // The user's edit: a small smooth bulge added to what was shown, folding nothing.
        const shown = poseJointedSkin(c.jointed, transforms);
        const shape = shown.map((q, i) => q + (i % 2 ? 0.4 : -0.3) * Math.sin(shown[i - (i % 2)] / 40));
        if (invertedCount(c.mesh.triangles, shape) > 0) continue;
        const rest = sculptJointedRest(c.jointed, transforms, shape);
        const again = poseJointedSkin(c.jointed, transforms, undefined, rest);
        for (let i = 0; i < shape.length; i++) expect(Math.abs(again[i] - shape[i]), `${c.name} bone ${k} ${i}`).toBeLessThan(1e-6);
        checked++;
      }
    }
    console.log(`edits kept in ${checked} limb turns whose seams ARAP folds`);
    expect(checked).toBeGreaterThan(10);
  });

  it('is invariant under turning the whole figure: the root turned with every pin gives the rest shape turned', () => {
    const c = characters.get('char4')!;
    const B = c.hierarchy.boneHead.length;
    const angle = 0.7;
    const [cx, cy] = [200, 300];
    const [cos, sin] = [Math.cos(angle), Math.sin(angle)];
    const transforms = new Float64Array(6 * (B + 1));
    for (let k = 0; k <= B; k++) transforms.set([cos, sin, -sin, cos, cx - cos * cx + sin * cy, cy - sin * cx - cos * cy], 6 * k);
    const posed = poseJointedSkin(c.jointed, transforms);
    const rest = c.mesh.vertices;
    let worst = 0;
    for (let v = 0; v < rest.length >> 1; v++) {
      const x = cx + cos * (rest[2 * v] - cx) - sin * (rest[2 * v + 1] - cy);
      const y = cy + sin * (rest[2 * v] - cx) + cos * (rest[2 * v + 1] - cy);
      worst = Math.max(worst, Math.hypot(posed[2 * v] - x, posed[2 * v + 1] - y));
    }
    expect(worst).toBeLessThan(1e-6);
  });
});

describe('findSeamBands', () => {
  it('bands a straight limb only near its hinge, within its reach on both sides', async () => {
    // A strip 0..100 × 0..20, part 0 (the root's) left of x = 50, bone 0 right of it; spacing 5.
    const xs: number[] = [];
    for (let y = 0; y <= 20; y += 5) for (let x = 0; x <= 100; x += 5) xs.push(x, y);
    const cols = 21;
    const triangles: number[] = [];
    for (let r = 0; r < 4; r++) for (let q = 0; q < 20; q++) { const a = r * cols + q; triangles.push(a, a + 1, a + cols, a + 1, a + cols + 1, a + cols); }
    const mesh = { vertices: Float64Array.from(xs), triangles: Uint32Array.from(triangles), neighbors: new Int32Array(triangles.length).fill(-1) };
    const labels = Int32Array.from({ length: xs.length / 2 }, (_, v) => (xs[2 * v] > 50 ? 0 : -1));
    const hierarchy = { root: 0, jointParent: Int32Array.of(-1, 0), jointBone: Int32Array.of(-1, 0), boneHead: Uint32Array.of(0), boneTail: Uint32Array.of(1), boneParent: Int32Array.of(-1), order: Uint32Array.of(0) };
    const bands = findSeamBands(mesh, labels, hierarchy, 5, { reach: 1, minReach: 0 });
    // The seam spans 20 px (half-width 10): vertices whose distance to a seam vertex is under 10 are banded.
    for (let v = 0; v < labels.length; v++) {
      const x = xs[2 * v];
      const seamDistance = x > 50 ? x - 55 : 50 - x;
      expect(bands[v], `x ${x}`).toBe(seamDistance < 10 ? 1 : 0);
    }
  });
});
