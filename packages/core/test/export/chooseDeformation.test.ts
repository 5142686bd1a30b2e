// Which deformation an export uses: smooth only when it folds nothing and its limb ends follow their bones.
import { beforeAll, describe, expect, it } from 'vitest';
import { buildRig, type Rig } from '../../src/index.ts';
import { buildPuppet } from '../../src/animate/buildPuppet.ts';
import { createMotion } from '../../src/animate/createMotion.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { chooseDeformation } from '../../src/export/chooseDeformation.ts';
import { skinLag } from '../../src/export/skinLag.ts';
import { drawingPath, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

let rig: Rig;
beforeAll(async () => {
  rig = buildRig(await loadPicture(drawingPath('char1', 'texture.png')));
});

describe('skinLag', () => {
  it('is 0 for the paper’s rigid parts (each end vertex moves exactly with its bone) and 0 at rest', () => {
    const wave = createMotion('wave', rig.skeleton, buildBoneHierarchy(rig.skeleton)).animation;
    expect(skinLag(buildPuppet(rig, { deformation: 'rigid' }), wave)).toBeLessThan(1e-9);
    const still = { ...wave, rotations: [] };
    expect(skinLag(buildPuppet(rig, { deformation: 'smooth' }), still)).toBeLessThan(1e-3);
  });

  it('measures the smooth puppet’s waving hand lagging its bone on char1 (the bands reach past the hand)', () => {
    const wave = createMotion('wave', rig.skeleton, buildBoneHierarchy(rig.skeleton)).animation;
    const lag = skinLag(buildPuppet(rig, { deformation: 'smooth' }), wave);
    console.log(`char1 wave: smooth limb-end lag ${lag.toFixed(1)} px`);
    expect(lag).toBeGreaterThan(0.03 * 602);
  });
});

describe('chooseDeformation', () => {
  it('falls back to rigid, saying why, when smooth lags; keeps smooth when asked; rigid when asked', () => {
    const wave = createMotion('wave', rig.skeleton, buildBoneHierarchy(rig.skeleton)).animation;
    const auto = chooseDeformation(rig, wave);
    expect(auto.puppet.deformation).toBe('rigid');
    expect(auto.reason).toMatch(/^smooth skinning (lags a limb end \d+ px behind its bone|folds \d+ triangles)/);
    const smooth = chooseDeformation(rig, wave, { deformation: 'smooth' });
    expect([smooth.puppet.deformation, smooth.reason]).toEqual(['smooth', undefined]);
    expect(chooseDeformation(rig, wave, { deformation: 'rigid' }).reason).toBe('rigid deformation asked for');
  });

  it('keeps smooth when nothing moves (no fold, no lag)', () => {
    const wave = createMotion('wave', rig.skeleton, buildBoneHierarchy(rig.skeleton)).animation;
    const still = chooseDeformation(rig, { ...wave, rotations: [] });
    expect([still.puppet.deformation, still.reason]).toEqual(['smooth', undefined]);
  });

  it('tries smooth on a mesh up to twice as fine as the default: player_stand (a small mesh) walks smooth, where the default mesh lags', async () => {
    const sprite = buildRig(await loadPicture(kenneyPath('player_stand')));
    const walk = createMotion('walk', sprite.skeleton, buildBoneHierarchy(sprite.skeleton)).animation;
    const chosen = chooseDeformation(sprite, walk);
    expect([chosen.puppet.deformation, chosen.reason]).toEqual(['smooth', undefined]);
    const coarse = chooseDeformation(sprite, walk, { density: 1 });
    expect(coarse.puppet.deformation).toBe('rigid');
    expect(coarse.reason).toMatch(/^smooth skinning lags a limb end/);
    // Twice as fine: about 4× the vertices of the default mesh.
    expect(chosen.puppet.mesh.vertices.length).toBeGreaterThan(3 * buildPuppet(sprite, { deformation: 'smooth' }).mesh.vertices.length);
  });
});
