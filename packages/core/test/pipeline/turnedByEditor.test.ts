// Metamorphic test with a real turn: every drawing and sprite turned by sharp (libvips, which resamples the picture and
// blends its edge with transparency, as an image editor does) by 15°, 30°, 45°, 60° and 75°. The metamorphic test's
// 90° turn moves pixels exactly; this one makes a new outline. Expected: the same counts of end and branch joints as
// upright, on all 16 characters. Before today's fixes 10 of 80 turns changed them (counted every 5°: 10 of 272): the
// drawings' transparent page was taken whole at 25–60° (2 ends); soldier_walk1 and player_walk1 kept their contact hole
// at 25°–40° (2 or 3 ends: a loop round it).
// Where the joints go is not asserted here: measured (one-off), branch points move 0.2–3.3 px on the sprites, end joints
// mostly 1–3 px, but up to 14 px where a flat or pointed end's corner wins (spikeMan_walk1's spikes, zombie_stand's
// soles), and 2–13 px on the drawings' hands.
import { describe, expect, it } from 'vitest';
import sharp from 'sharp';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind } from '../../src/types.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

const counts = (rig: ReturnType<typeof buildRig>) => {
  const kinds = Array.from(rig.skeleton.jointKinds);
  return { ends: kinds.filter((k) => k === JointKind.end).length, branches: kinds.filter((k) => k === JointKind.branch).length };
};

describe('the skeleton of a picture turned by an image editor', () => {
  for (const name of [...kenneyNames, ...drawingNames]) {
    it(`${name}: turned 15°–75° it keeps its counts of end and branch joints`, async () => {
      const path = name.startsWith('char') ? drawingPath(name, 'texture.png') : kenneyPath(name);
      const upright = counts(buildRig(await loadPicture(path)));
      for (const degrees of [15, 30, 45, 60, 75]) {
        const { data, info } = await sharp(path).ensureAlpha().rotate(degrees, { background: { r: 0, g: 0, b: 0, alpha: 0 } }).raw().toBuffer({ resolveWithObject: true });
        const rig = buildRig({ width: info.width, height: info.height, data: new Uint8Array(data) });
        expect(counts(rig), `${name} at ${degrees}°`).toEqual(upright);
      }
    });
  }
});
