// Report (figures, not a pass/fail test): what the jointed skin leaves folded and what its untangling costs, on every
// shared character — random compound poses (every bone at once, seeded), the drawings' limbs at ±90°, char1's head
// turned 0→90° degree by degree, and figures crumpled by every bone turned up to 150°. The one-off figures of
// issue 4's notes. Run: npx tsx packages/core/bench/jointedFolds.report.ts  (prints JSON; milliseconds are noisy)
import { characterNames, loadCharacter } from '../test/skin/characters.ts';
import { limbBones } from '../test/skin/follow.ts';
import { precomputeJointedSkin } from '../src/skin/precomputeJointedSkin.ts';
import { poseJointedSkin, solveJointedSeams } from '../src/skin/poseJointedSkin.ts';
import { poseSkeleton } from '../src/hierarchy/poseSkeleton.ts';
import { foldedTriangles } from '../src/export/foldedTriangles.ts';

const characters = await Promise.all(characterNames.map(async (name) => {
  const c = await loadCharacter(name);
  return { ...c, name, skin: precomputeJointedSkin(c.mesh, c.rig.mesh, c.rig.skeleton, c.hierarchy) };
}));
type Loaded = (typeof characters)[number];
/** Folded triangles: area of the other sign than at rest, or 0. */
const folds = (c: Loaded, posed: Float64Array) => foldedTriangles(c.mesh, posed, Number.MIN_VALUE);
const transformsOf = (c: Loaded, angles: Float64Array) => poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles }).transforms;
/** A linear congruential generator, so that every run poses the same figures. */
const generator = (seed: number) => () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;

/** 15 poses per character, every bone uniform in ±`degrees`. */
function compound(degrees: number) {
  const random = generator(7);
  const out = { degrees, poses: 0, arapFolds: 0, arapPoses: 0, folds: 0, foldPoses: 0 };
  for (const c of characters) {
    for (let r = 0; r < 15; r++) {
      const angles = Float64Array.from({ length: c.hierarchy.boneHead.length }, () => ((2 * random() - 1) * degrees * Math.PI) / 180);
      const transforms = transformsOf(c, angles);
      const arap = folds(c, solveJointedSeams(c.skin, transforms));
      const left = folds(c, poseJointedSkin(c.skin, transforms));
      out.poses++;
      out.arapFolds += arap;
      out.arapPoses += arap > 0 ? 1 : 0;
      out.folds += left;
      out.foldPoses += left > 0 ? 1 : 0;
    }
  }
  return out;
}

/** Each limb of the four drawings alone at ±90°. */
function drawingLimbs() {
  const out = { turns: 0, foldTurns: 0, folds: 0 };
  for (const c of characters.filter((d) => d.name.startsWith('char'))) {
    for (const k of limbBones(c)) {
      for (const angle of [Math.PI / 2, -Math.PI / 2]) {
        const angles = new Float64Array(c.hierarchy.boneHead.length);
        angles[k] = angle;
        const left = folds(c, poseJointedSkin(c.skin, transformsOf(c, angles)));
        out.turns++;
        out.folds += left;
        out.foldTurns += left > 0 ? 1 : 0;
      }
    }
  }
  return out;
}

/** char1's head bone (the bone ending at the topmost end joint) turned 0→90° in 1° steps: best of 3 per frame. */
function headSweep() {
  const c = characters.find((d) => d.name === 'char1')!;
  const { joints } = c.rig.skeleton;
  const head = Array.from(c.hierarchy.boneTail).reduce((best, tail, k) => (joints[2 * tail + 1] < joints[2 * c.hierarchy.boneTail[best] + 1] ? k : best), 0);
  const times: number[] = [];
  let foldFrames = 0;
  const out = new Float64Array(c.mesh.vertices.length);
  for (let degrees = 0; degrees <= 90; degrees++) {
    const angles = new Float64Array(c.hierarchy.boneHead.length);
    angles[head] = (degrees * Math.PI) / 180;
    const transforms = transformsOf(c, angles);
    let best = Infinity;
    for (let r = 0; r < 3; r++) {
      const t = performance.now();
      poseJointedSkin(c.skin, transforms, out);
      best = Math.min(best, performance.now() - t);
    }
    times.push(best);
    if (folds(c, out) > 0) foldFrames++;
  }
  const sorted = [...times].sort((a, b) => a - b);
  return { bone: head, frames: times.length, foldFrames, medianMs: +sorted[45].toFixed(2), p90Ms: +sorted[81].toFixed(2), maxMs: +sorted[90].toFixed(2), framesOver16Ms: times.filter((t) => t > 16).length };
}

/** 40 poses per character, every bone uniform in ±90° or ±150° (alternately): the slowest frame. */
function crumpled() {
  const random = generator(11);
  let worst = 0;
  let where = '';
  for (const c of characters) {
    for (let r = 0; r < 40; r++) {
      const degrees = r % 2 ? 90 : 150;
      const angles = Float64Array.from({ length: c.hierarchy.boneHead.length }, () => ((2 * random() - 1) * degrees * Math.PI) / 180);
      const transforms = transformsOf(c, angles);
      const t = performance.now();
      poseJointedSkin(c.skin, transforms);
      const ms = performance.now() - t;
      if (ms > worst) [worst, where] = [ms, `${c.name} pose ${r} (${c.mesh.vertices.length / 2} vertices)`];
    }
  }
  return { worstMs: +worst.toFixed(1), where };
}

console.log(JSON.stringify({ compound: [compound(90), compound(45)], drawingLimbsAt90: drawingLimbs(), headSweep: headSweep(), crumpled: crumpled() }, null, 2));
