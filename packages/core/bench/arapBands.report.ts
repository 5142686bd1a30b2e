// Report (not a speed bench), for issue 4's next step: FK posing by ARAP between rigid part cores instead of by
// skinning bands. Every vertex of each part farther than F × (its seam's length) from the seams with the other parts
// is pinned to its bone's rigid transform (the root's part to the root's); the vertices near the seams are free and
// solved by ARAP (precomputeArap once per character, solveArap per pose). Limb ends then follow their bones exactly
// where they are pinned; the figures are how many single-bone turns by ±ANGLE invert a triangle, and how far the
// vertex nearest each end joint lags behind its bone's rigid map (0 where it is pinned).
// Run: npx tsx packages/core/bench/arapBands.report.ts [F=0.5] [ANGLE=90]  (prints a line per character, then JSON)
import { loadCharacter, characterNames } from '../test/skin/characters.ts';
import { poseSkeleton } from '../src/hierarchy/poseSkeleton.ts';
import { precomputeArap } from '../src/arap/precomputeArap.ts';
import { solveArap } from '../src/arap/solveArap.ts';
import { nearestVertex } from '../src/math/nearestVertex.ts';
import { JointKind } from '../src/types.ts';

const F = Number(process.argv[2] ?? 0.5);
const angle = (Number(process.argv[3] ?? 90) * Math.PI) / 180;
const rows: Record<string, unknown>[] = [];
let turns = 0;
let foldingTurns = 0;
let folded = 0;
let worstLag = 0;
for (const name of characterNames) {
  const { mesh, hierarchy, rig, weights } = await loadCharacter(name);
  const labels = weights.labels!;
  const [n, p, t, boneCount] = [labels.length, mesh.vertices, mesh.triangles, hierarchy.boneHead.length];
  const neighbours: number[][] = Array.from({ length: n }, () => []);
  for (let i = 0; i < t.length; i += 3) for (let c = 0; c < 3; c++) neighbours[t[i + c]].push(t[i + ((c + 1) % 3)]), neighbours[t[i + ((c + 1) % 3)]].push(t[i + c]);
  // Seams: per pair of adjacent part labels, the vertices of either part next to the other.
  const seams = new Map<string, Set<number>>();
  for (let v = 0; v < n; v++) {
    for (const u of neighbours[v]) {
      if (labels[u] === labels[v]) continue;
      const key = `${Math.min(labels[u], labels[v])},${Math.max(labels[u], labels[v])}`;
      if (!seams.has(key)) seams.set(key, new Set());
      seams.get(key)!.add(v);
    }
  }
  const free = new Uint8Array(n);
  for (const [key, seam] of seams) {
    const [a, b] = key.split(',').map(Number);
    let length = 0;
    for (const i of seam) for (const j of seam) length = Math.max(length, Math.hypot(p[2 * i] - p[2 * j], p[2 * i + 1] - p[2 * j + 1]));
    const reach = Math.max(F * length, 3 * mesh.spacing);
    for (let v = 0; v < n; v++) {
      if (labels[v] !== a && labels[v] !== b) continue;
      for (const q of seam) if (Math.hypot(p[2 * v] - p[2 * q], p[2 * v + 1] - p[2 * q + 1]) < reach) { free[v] = 1; break; }
    }
  }
  const pins: number[] = [];
  for (let v = 0; v < n; v++) if (!free[v]) pins.push(v);
  const started = performance.now();
  const pre = precomputeArap(mesh, Int32Array.from(pins));
  const precomputeMs = performance.now() - started;
  // The limb ends (end joints) and the bone of each: the mesh vertex nearest the joint should move with that bone.
  const ends: [number, number][] = [];
  const { joints, jointKinds, bones } = rig.skeleton;
  for (let k = 0; k < boneCount; k++) for (const j of [bones[2 * k], bones[2 * k + 1]]) if (jointKinds[j] === JointKind.end) ends.push([nearestVertex(p, joints[2 * j], joints[2 * j + 1]), k]);
  let lag = 0;
  let solveMs = 0;
  let characterFolding = 0;
  let characterFolded = 0;
  for (let k = 0; k < boneCount; k++) {
    for (const sign of [1, -1]) {
      const angles = new Float64Array(boneCount);
      angles[k] = sign * angle;
      const m = poseSkeleton(hierarchy, rig.skeleton.joints, { angles }).transforms;
      const targets = new Float64Array(2 * pins.length);
      pins.forEach((v, i) => {
        const b = labels[v] < 0 ? boneCount : labels[v];
        targets[2 * i] = m[6 * b] * p[2 * v] + m[6 * b + 2] * p[2 * v + 1] + m[6 * b + 4];
        targets[2 * i + 1] = m[6 * b + 1] * p[2 * v] + m[6 * b + 3] * p[2 * v + 1] + m[6 * b + 5];
      });
      const s = performance.now();
      const q = solveArap(pre, targets);
      solveMs += performance.now() - s;
      for (const [v, b] of ends) {
        const x = m[6 * b] * p[2 * v] + m[6 * b + 2] * p[2 * v + 1] + m[6 * b + 4];
        const y = m[6 * b + 1] * p[2 * v] + m[6 * b + 3] * p[2 * v + 1] + m[6 * b + 5];
        lag = Math.max(lag, Math.hypot(q[2 * v] - x, q[2 * v + 1] - y));
      }
      let inverted = 0;
      for (let i = 0; i < t.length; i += 3) {
        const [a, b, c] = [t[i], t[i + 1], t[i + 2]];
        if (!((q[2 * b + 1] - q[2 * a + 1]) * (q[2 * c] - q[2 * a]) - (q[2 * b] - q[2 * a]) * (q[2 * c + 1] - q[2 * a + 1]) > 0)) inverted++;
      }
      turns++;
      if (inverted > 0) foldingTurns++, characterFolding++;
      folded += inverted;
      characterFolded += inverted;
    }
  }
  rows.push({ name, vertices: n, free: n - pins.length, precomputeMs: Math.round(precomputeMs), solveMs: +(solveMs / (2 * boneCount)).toFixed(2), foldingTurns: `${characterFolding}/${2 * boneCount}`, invertedTriangles: characterFolded, endLagPx: +lag.toFixed(1) });
  worstLag = Math.max(worstLag, lag);
}
console.log(JSON.stringify({ seamReach: F, turnDegrees: (angle * 180) / Math.PI, turns, foldingTurns, invertedTriangles: folded, worstEndLagPx: +worstLag.toFixed(1), characters: rows }, null, 2));
