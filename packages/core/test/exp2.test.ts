import { it } from 'vitest';
import { buildRig } from '../src/pipeline/buildRig.ts';
import { kenneyPath, loadPicture } from './helpers/loadPicture.ts';
import { scale2 } from './pipeline/transformPicture.ts';
import { drawSkeleton } from './skeleton/drawSkeleton.ts';
it('exp2', async () => {
  for (const name of (process.env.NAMES ?? 'ladyBug_walk').split(',')) {
    const pic = await loadPicture(kenneyPath(name));
    for (const [label, p] of [['x2', scale2.apply(pic)], ['x1', pic]] as const) {
      const rig = buildRig(p);
      await drawSkeleton(`/tmp/${name}_${label}.png`, rig.mask!, rig.mesh, rig.axis, rig.skeleton);
    }
  }
});
