// Report (not a speed bench): how far smooth skinning's limb ends lag their bones in each motion preset, on every
// shared character (skinLag over createMotion on a smooth buildPuppet). The figures issue 4's notes quote.
// Run: npx tsx packages/core/bench/skinLag.report.ts  (prints JSON; pixels, and the 3 % export tolerance)
import { buildRig } from '../src/pipeline/buildRig.ts';
import { buildPuppet } from '../src/animate/buildPuppet.ts';
import { createMotion, motionNames } from '../src/animate/createMotion.ts';
import { skinLag } from '../src/export/skinLag.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../test/helpers/loadPicture.ts';

const characters = [...drawingNames.map((n) => [n, drawingPath(n, 'texture.png')]), ...kenneyNames.map((n) => [n, kenneyPath(n)])];
const rows: Record<string, unknown>[] = [];
for (const [name, path] of characters) {
  const rig = buildRig(await loadPicture(path));
  const puppet = buildPuppet(rig, { deformation: 'smooth' });
  const lag: Record<string, number> = {};
  for (const motion of motionNames) lag[motion] = Math.round(skinLag(puppet, createMotion(motion, rig.skeleton, puppet.hierarchy).animation));
  rows.push({ name, size: Math.max(rig.width, rig.height), tolerance: Math.round(0.03 * Math.max(rig.width, rig.height)), lag });
}
console.log(JSON.stringify({ lagPx: rows }, null, 2));
