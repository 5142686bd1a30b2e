// Test-only measures of how well a smooth-skinned limb follows its bone (printed by skin.test.ts).
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { skinVertices } from '../../src/skin/skinVertices.ts';
import { labelBoneRegions } from '../../src/skin/labelBoneRegions.ts';
import { circumcircle } from '../../src/skeleton/circumcircle.ts';
import { JointKind } from '../../src/types.ts';
import type { Character } from './characters.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { refineMesh } from '../../src/refine/refineMesh.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { computeSkinWeights } from '../../src/skin/computeSkinWeights.ts';

/**
 * How well bone k's limb follows it when k alone turns by +90°: the mean share of the turn taken by its tip region
 * (the vertices of k's part or below within the local half-width of its tail joint, angle measured about its
 * pivot), and how many vertices of the part or below end within 1 px of the bone's rigid map.
 */
export function follow(c: Character, k: number): { share: number; tipCount: number; endShare: number; endCount: number; near: number; total: number } {
  const { mesh, hierarchy: h, rig } = c;
  const labels = c.weights.labels!;
  const B = h.boneHead.length;
  const below = new Uint8Array(B);
  for (const b of h.order) if (b === k || (h.boneParent[b] >= 0 && below[h.boneParent[b]])) below[b] = 1;
  const angles = new Float64Array(B);
  angles[k] = Math.PI / 2;
  const transforms = poseSkeleton(h, rig.skeleton.joints, { angles }).transforms;
  const posed = skinVertices(mesh.vertices, c.weights, transforms);
  const [px, py] = [c.weights.pivots![2 * k], c.weights.pivots![2 * k + 1]];
  const tail = h.boneTail[k];
  const [tx, ty] = [rig.skeleton.joints[2 * tail], rig.skeleton.joints[2 * tail + 1]];
  const reach = Math.max(distanceToContour(rig.polygon.points, tx, ty), 2 * c.mesh.spacing);
  // The limb's far ends: the end joints at the tails of k's subtree, each with its local half-width.
  const ends: number[] = [];
  for (let b = 0; b < B; b++) {
    const e = h.boneTail[b];
    if (below[b] && rig.skeleton.jointKinds[e] === 0) ends.push(rig.skeleton.joints[2 * e], rig.skeleton.joints[2 * e + 1], Math.max(distanceToContour(rig.polygon.points, rig.skeleton.joints[2 * e], rig.skeleton.joints[2 * e + 1]), 2 * c.mesh.spacing));
  }
  const t = transforms.subarray(6 * k, 6 * k + 6);
  let sum = 0;
  let tipCount = 0;
  let endSum = 0;
  let endCount = 0;
  let near = 0;
  let total = 0;
  for (let v = 0; v < mesh.vertices.length / 2; v++) {
    if (!(labels[v] >= 0 && below[labels[v]])) continue;
    const [x, y] = [mesh.vertices[2 * v], mesh.vertices[2 * v + 1]];
    total++;
    if (Math.hypot(posed[2 * v] - (t[0] * x + t[2] * y + t[4]), posed[2 * v + 1] - (t[1] * x + t[3] * y + t[5])) <= 1) near++;
    const turned = Math.atan2((x - px) * (posed[2 * v + 1] - py) - (y - py) * (posed[2 * v] - px), (x - px) * (posed[2 * v] - px) + (y - py) * (posed[2 * v + 1] - py)) / (Math.PI / 2);
    for (let i = 0; i < ends.length; i += 3) {
      if (Math.hypot(x - ends[i], y - ends[i + 1]) > ends[i + 2]) continue;
      endSum += turned;
      endCount++;
      break;
    }
    if (Math.hypot(x - tx, y - ty) > reach) continue;
    sum += turned;
    tipCount++;
  }
  return { share: tipCount > 0 ? sum / tipCount : 0, tipCount, endShare: endCount > 0 ? endSum / endCount : 0, endCount, near, total };
}

/**
 * The first bone of each limb, as a click on the limb picks it: from each end joint (but the root) up its chain to
 * the bone that starts at a branch point or at a limb root (a joint inside its branch point's disc, the
 * junction triangle's circumcircle: see `findLimbRoot`), whichever comes first.
 */
export function limbBones(c: Character): number[] {
  const { hierarchy: h, rig } = c;
  const { joints, jointKinds, jointTriangles } = rig.skeleton;
  const inBranchDisc = (j: number, branch: number) => {
    const disc = circumcircle(rig.mesh, jointTriangles[branch]);
    return disc !== null && Math.hypot(joints[2 * j] - disc.x, joints[2 * j + 1] - disc.y) < disc.r;
  };
  const out = new Set<number>();
  for (let e = 0; e < jointKinds.length; e++) {
    if (jointKinds[e] !== JointKind.end || e === h.root || h.jointBone[e] < 0) continue;
    let k = h.jointBone[e];
    for (;;) {
      const head = h.boneHead[k];
      const parent = h.boneParent[k];
      if (jointKinds[head] === JointKind.branch || parent < 0) break;
      const above = h.boneHead[parent];
      if (jointKinds[above] === JointKind.branch && inBranchDisc(head, above)) break;
      k = parent;
    }
    out.add(k);
  }
  return [...out];
}

/** Farthest distance from (x, y) of a vertex of bone k's pick region (CDT triangles of k and below) shared with a triangle outside it. */
export function pickBorderRadius(c: Character, k: number, x: number, y: number): number {
  const h = c.hierarchy;
  const labels = labelBoneRegions(c.rig.mesh, c.rig.skeleton, h);
  const inside = (b: number) => {
    for (let q = b; q >= 0; q = h.boneParent[q]) if (q === k) return true;
    return false;
  };
  const { vertices: v, triangles: t } = c.rig.mesh;
  const state = new Uint8Array(v.length / 2);
  for (let i = 0; i < t.length; i++) state[t[i]] |= inside(labels[(i / 3) | 0]) ? 1 : 2;
  let best = 0;
  for (let i = 0; i < state.length; i++) if (state[i] === 3) best = Math.max(best, Math.hypot(v[2 * i] - x, v[2 * i + 1] - y));
  return best;
}
/** Distance from (x, y) to the closed polygon `p` = [x0, y0, ...], pixels. */
export function distanceToContour(p: Float64Array, x: number, y: number): number {
  let best = Infinity;
  for (let i = 0, j = p.length / 2 - 1; i < p.length / 2; j = i++) {
    const [ax, ay, ex, ey] = [p[2 * j], p[2 * j + 1], p[2 * i] - p[2 * j], p[2 * i + 1] - p[2 * j + 1]];
    const s = Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)));
    best = Math.min(best, Math.hypot(x - ax - s * ex, y - ay - s * ey));
  }
  return best;
}

/** The character rebuilt with the paper's bones only (`bendJoints: false`: no elbows, no limb roots), same mesh settings. */
export function withoutBends(c: Character): Character {
  const rig = buildRig(c.picture, { holes: false, skeleton: { bendJoints: false } });
  const mesh = refineMesh(rig.mesh);
  const hierarchy = buildBoneHierarchy(rig.skeleton);
  return { name: c.name, picture: c.picture, rig, mesh, hierarchy, weights: computeSkinWeights(mesh, rig.mesh, rig.skeleton, hierarchy) };
}

/** The end joint at the far end of bone k's chain (following its first child at each joint). */
export function limbEnd(c: Character, k: number): number {
  const { boneHead, boneTail } = c.hierarchy;
  let tail = boneTail[k];
  while (c.rig.skeleton.jointKinds[tail] !== JointKind.end) {
    const child = boneHead.indexOf(tail);
    if (child < 0) break;
    tail = boneTail[child];
  }
  return tail;
}

/** The joint nearest (x, y). */
export function nearestJoint(joints: Float64Array, x: number, y: number): number {
  let best = 0;
  for (let j = 1; j < joints.length / 2; j++) if (Math.hypot(joints[2 * j] - x, joints[2 * j + 1] - y) < Math.hypot(joints[2 * best] - x, joints[2 * best + 1] - y)) best = j;
  return best;
}
