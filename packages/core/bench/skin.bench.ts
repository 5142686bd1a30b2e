// Bench: linear blend skinning at 20k vertices and skinning-weight computation at 5k, on char1.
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
const frameTimes: number[] = [];
for (let i = 0; i < 600; i++) {
  for (let k = 0; k < angles.length; k++) angles[k] = 0.6 * Math.sin(i * 0.05 + k);
  const t = performance.now();
  poseSkeleton(hierarchy, rig.skeleton.joints, { angles }, posed);
  skinVertices(large.mesh.vertices, weights, posed.transforms, out);
  frameTimes.push(performance.now() - t);
}
const warm = frameTimes.slice(100);

console.log(JSON.stringify({
  character: 'char1',
  bones: angles.length,
  lbsFrame: { vertices: large.mesh.vertices.length / 2, medianMs: +median(warm).toFixed(4), p90Ms: +[...warm].sort((a, b) => a - b)[Math.floor(warm.length * 0.9)].toFixed(4), targetMs: 0.5, includes: 'poseSkeleton + skinVertices' },
  skinWeights: { vertices: small.mesh.vertices.length / 2, medianMs: +median(weightTimes).toFixed(2) },
  refineMesh: { vertices: small.mesh.vertices.length / 2, medianMs: +median(refineTimes).toFixed(2) },
}, null, 2));
