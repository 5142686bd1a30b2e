// Report (not a speed bench): which deformation an export of each motion preset gets (`chooseDeformation`) on every
// shared character, with the default mesh (density 1) and with the export's own (finer, within its vertex budget).
// The figures issue 4's notes quote. Run: npx tsx packages/core/bench/exportChoice.report.ts  (prints JSON)
import { buildRig } from '../src/pipeline/buildRig.ts';
import { buildBoneHierarchy } from '../src/hierarchy/buildBoneHierarchy.ts';
import { createMotion, motionNames } from '../src/animate/createMotion.ts';
import { chooseDeformation } from '../src/export/chooseDeformation.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../test/helpers/loadPicture.ts';

const characters = [...drawingNames.map((n) => [n, drawingPath(n, 'texture.png')]), ...kenneyNames.map((n) => [n, kenneyPath(n)])];
const rows: Record<string, unknown>[] = [];
const smooth = { defaultMesh: 0, exportMesh: 0 };
for (const [name, path] of characters) {
  const rig = buildRig(await loadPicture(path));
  const hierarchy = buildBoneHierarchy(rig.skeleton);
  const choice: Record<string, string> = {};
  for (const motion of motionNames) {
    const animation = createMotion(motion, rig.skeleton, hierarchy).animation;
    const coarse = chooseDeformation(rig, animation, { density: 1 }).puppet.deformation;
    const chosen = chooseDeformation(rig, animation).puppet.deformation;
    if (coarse === 'smooth') smooth.defaultMesh++;
    if (chosen === 'smooth') smooth.exportMesh++;
    choice[motion] = `${coarse} → ${chosen}`;
  }
  rows.push({ name, choice });
}
console.log(JSON.stringify({ exports: characters.length * motionNames.length, smooth, characters: rows }, null, 2));
