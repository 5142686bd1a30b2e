// Bench: skinning at 20k vertices (by angle, as the smooth skin does, and as plain linear blend skinning) and skinning-weight computation at 5k, on char1; the jointed skin's
// precomputation (labels, bands, ARAP factorisation) and frame (poseSkeleton + poseJointedSkin) at 2.5k (the editor's
// mesh), 5k and 20k, with LBS on the same mesh in the same run as the baseline of its frame ratio; and the jointed
// frames that fold (char1's bones at ±90°), against ARAP's solve alone.
// Run: npx tsx packages/core/bench/skin.bench.ts  (prints JSON; milliseconds, medians)
import sharp from 'sharp';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, resolve } from 'node:path';
import { buildRig } from '../src/pipeline/buildRig.ts';
import { refineMesh } from '../src/refine/refineMesh.ts';
import { buildBoneHierarchy } from '../src/hierarchy/buildBoneHierarchy.ts';
import { poseSkeleton } from '../src/hierarchy/poseSkeleton.ts';
import { computeSkinWeights } from '../src/skin/computeSkinWeights.ts';
import { skinVertices } from '../src/skin/skinVertices.ts';
import { precomputeJointedSkin } from '../src/skin/precomputeJointedSkin.ts';
import { poseJointedSkin, solveJointedSeams } from '../src/skin/poseJointedSkin.ts';
import { prepareDeformation } from '../src/posing/prepareDeformation.ts';
import { foldedTriangles } from '../src/export/foldedTriangles.ts';

const here = dirname(fileURLToPath(import.meta.url));
const path = resolve(here, '../../../../shared/data/animated-drawings/characters/char1/texture.png');
const { data, info } = await sharp(readFileSync(path)).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
const rig = buildRig({ width: info.width, height: info.height, data: new Uint8Array(data.buffer, data.byteOffset, data.length) });
const hierarchy = buildBoneHierarchy(rig.skeleton);

/** The density that gives about `target` vertices (count grows as density²). */
function meshOf(target: number) {
  const base = refineMesh(rig.mesh).vertices.length / 2;
  let density = Math.sqrt(target / base);
  let mesh = refineMesh(rig.mesh, { density });
  density *= Math.sqrt(target / (mesh.vertices.length / 2));
  mesh = refineMesh(rig.mesh, { density });
  return { mesh, density };
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[sorted.length >> 1];
}

const small = meshOf(5000);
const weightTimes: number[] = [];
for (let i = 0; i < 15; i++) {
  const t = performance.now();
  computeSkinWeights(small.mesh, rig.mesh, rig.skeleton, hierarchy);
  weightTimes.push(performance.now() - t);
}
const refineTimes: number[] = [];
for (let i = 0; i < 7; i++) {
  const t = performance.now();
  refineMesh(rig.mesh, { density: small.density });
  refineTimes.push(performance.now() - t);
}

const large = meshOf(20000);
const weights = computeSkinWeights(large.mesh, rig.mesh, rig.skeleton, hierarchy);
const angles = new Float64Array(hierarchy.boneHead.length);
const posed = { joints: new Float64Array(rig.skeleton.joints.length), transforms: new Float64Array(6 * (angles.length + 1)) };
const out = new Float64Array(large.mesh.vertices.length);
// The same weights as a plain linear blend of the bones' matrices (no pivots: skinVertices' LBS mode), alternated
// frame by frame with the angle blend the smooth skin uses.
const matrixBlend = { bonesPerVertex: weights.bonesPerVertex, bones: weights.bones, weights: weights.weights };
const frameTimes: number[] = [];
const matrixTimes: number[] = [];
for (let i = 0; i < 1200; i++) {
  for (let k = 0; k < angles.length; k++) angles[k] = 0.6 * Math.sin(i * 0.05 + k);
  const t = performance.now();
  poseSkeleton(hierarchy, rig.skeleton.joints, { angles }, posed);
  skinVertices(large.mesh.vertices, i % 2 ? matrixBlend : weights, posed.transforms, out);
  (i % 2 ? matrixTimes : frameTimes).push(performance.now() - t);
}
const warm = frameTimes.slice(100);
const warmMatrix = matrixTimes.slice(100);

/** The jointed skin on a mesh of about `target` vertices: precomputation and frame medians, and LBS's frame on the same mesh. */
function jointedOn(target: number) {
  const { mesh } = meshOf(target);
  const precomputeTimes: number[] = [];
  let skin = precomputeJointedSkin(mesh, rig.mesh, rig.skeleton, hierarchy);
  for (let i = 0; i < 5; i++) {
    const t = performance.now();
    skin = precomputeJointedSkin(mesh, rig.mesh, rig.skeleton, hierarchy);
    precomputeTimes.push(performance.now() - t);
  }
  const lbs = computeSkinWeights(mesh, rig.mesh, rig.skeleton, hierarchy);
  const result = new Float64Array(mesh.vertices.length);
  const jointedTimes: number[] = [];
  const lbsTimes: number[] = [];
  for (let i = 0; i < 160; i++) {
    for (let k = 0; k < angles.length; k++) angles[k] = 0.6 * Math.sin(i * 0.05 + k);
    let t = performance.now();
    poseSkeleton(hierarchy, rig.skeleton.joints, { angles }, posed);
    poseJointedSkin(skin, posed.transforms, result);
    jointedTimes.push(performance.now() - t);
    t = performance.now();
    poseSkeleton(hierarchy, rig.skeleton.joints, { angles }, posed);
    skinVertices(mesh.vertices, lbs, posed.transforms, result);
    lbsTimes.push(performance.now() - t);
  }
  const frame = median(jointedTimes.slice(40));
  const baseline = median(lbsTimes.slice(40));
  let banded = 0;
  for (const b of skin.bands) banded += b;
  return { vertices: mesh.vertices.length / 2, banded, precomputeMs: +median(precomputeTimes).toFixed(1), frameMs: +frame.toFixed(3), lbsFrameMs: +baseline.toFixed(4), frameOverLbs: +(frame / baseline).toFixed(1) };
}
const jointed = [2500, 5000, 20000].map(jointedOn);

/**
 * Frames that fold: every bone of char1 alone at ±90° on the editor's mesh, where ARAP's solve folds triangles,
 * posed whole (ARAP, settling, untangling: local moves, then `smoothOutFolds` where folds are left), against ARAP's
 * solve and settling alone in the same run (the baseline: what each frame costs anyway). Best of 5 per turn.
 */
function foldingFrames() {
  const deformation = prepareDeformation(rig);
  const skin = precomputeJointedSkin(deformation.mesh, rig.mesh, rig.skeleton, deformation.hierarchy);
  const turned = new Float64Array(deformation.hierarchy.boneHead.length);
  const result = new Float64Array(deformation.mesh.vertices.length);
  const whole: number[] = [];
  const alone: number[] = [];
  let arapFolds = 0;
  let folds = 0;
  for (let k = 0; k < turned.length; k++) {
    for (const angle of [Math.PI / 2, -Math.PI / 2]) {
      turned.fill(0);
      turned[k] = angle;
      const { transforms } = poseSkeleton(deformation.hierarchy, rig.skeleton.joints, { angles: turned });
      const folded = foldedTriangles(deformation.mesh, solveJointedSeams(skin, transforms, result), Number.MIN_VALUE);
      if (folded === 0) continue;
      arapFolds += folded;
      let best = Infinity;
      let bestAlone = Infinity;
      for (let i = 0; i < 5; i++) {
        let t = performance.now();
        poseJointedSkin(skin, transforms, result);
        best = Math.min(best, performance.now() - t);
        t = performance.now();
        solveJointedSeams(skin, transforms, result);
        bestAlone = Math.min(bestAlone, performance.now() - t);
      }
      folds += foldedTriangles(deformation.mesh, poseJointedSkin(skin, transforms, result), Number.MIN_VALUE);
      whole.push(best);
      alone.push(bestAlone);
    }
  }
  const sorted = [...whole].sort((a, b) => a - b);
  return {
    vertices: deformation.mesh.vertices.length / 2,
    turns: whole.length,
    arapFolds,
    foldsLeft: folds,
    medianMs: +median(whole).toFixed(2),
    maxMs: +sorted[sorted.length - 1].toFixed(2),
    arapAloneMedianMs: +median(alone).toFixed(2),
    medianOverArapAlone: +(median(whole) / median(alone)).toFixed(1),
  };
}
const folding = foldingFrames();

console.log(JSON.stringify({
  character: 'char1',
  bones: angles.length,
  lbsFrame: { vertices: large.mesh.vertices.length / 2, medianMs: +median(warm).toFixed(4), p90Ms: +[...warm].sort((a, b) => a - b)[Math.floor(warm.length * 0.9)].toFixed(4), targetMs: 0.5, includes: 'poseSkeleton + skinVertices', blend: 'by angle about the pivots (the smooth skin)' },
  lbsMatrixFrame: { vertices: large.mesh.vertices.length / 2, medianMs: +median(warmMatrix).toFixed(4), p90Ms: +[...warmMatrix].sort((a, b) => a - b)[Math.floor(warmMatrix.length * 0.9)].toFixed(4), targetMs: 0.5, includes: 'poseSkeleton + skinVertices', blend: 'of the bones\' matrices, 4 slots per vertex (plain LBS), same weights' },
  skinWeights: { vertices: small.mesh.vertices.length / 2, medianMs: +median(weightTimes).toFixed(2) },
  refineMesh: { vertices: small.mesh.vertices.length / 2, medianMs: +median(refineTimes).toFixed(2) },
  jointedSkin: { note: 'precomputeJointedSkin once per rig; a frame is poseSkeleton + poseJointedSkin (one solveArap), against LBS on the same mesh', meshes: jointed },
  jointedFoldingFrames: { note: 'each bone of char1 alone at ±90° whose ARAP solve folds, on the editor\'s mesh: poseJointedSkin whole (untangling included) against solveJointedSeams alone, best of 5 per turn', ...folding },
}, null, 2));
