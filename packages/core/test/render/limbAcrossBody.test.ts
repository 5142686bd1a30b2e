// Bug: char1's forearm turned 90° into its belly by the jointed skin vanished from `hone pose --jointed` and from
// exports. The seam bands' ARAP solve nudges the body by up to a few pixels, so the belly's triangles counted as
// moved too, and drawn first-wins in mesh order they covered the forearm. Now the most moved triangles win.
import { describe, expect, it, beforeAll } from 'vitest';
import { buildRig, type Rig } from '../../src/pipeline/buildRig.ts';
import { prepareDeformation, type Deformation } from '../../src/posing/prepareDeformation.ts';
import { precomputeJointedSkin } from '../../src/skin/precomputeJointedSkin.ts';
import { turnPartSmoothly } from '../../src/posing/turnPartSmoothly.ts';
import { posePicture } from '../../src/render/posePicture.ts';
import { renderFrame } from '../../src/export/renderFrame.ts';
import { cutoutTexture } from '../../src/export/cutoutTexture.ts';
import { rankMovedTriangles } from '../../src/render/rankMovedTriangles.ts';
import type { Picture } from '../../src/types.ts';
import { drawingPath, loadPicture } from '../helpers/loadPicture.ts';

/** Rec. 601 luma of pixel (x, y), rounded to the nearest pixel. */
const luma = (p: Picture, x: number, y: number) => {
  const i = 4 * (Math.round(y) * p.width + Math.round(x));
  return 0.299 * p.data[i] + 0.587 * p.data[i + 1] + 0.114 * p.data[i + 2];
};

describe('a limb turned across the body is drawn over it', () => {
  let picture: Picture;
  let rig: Rig;
  let deformation: Deformation;
  let posed: Float64Array;
  /** The turned forearm's vertices on ink (dark at rest), far from where they started. */
  let inkVertices: number[];
  beforeAll(async () => {
    picture = await loadPicture(drawingPath('char1', 'texture.png'));
    rig = buildRig(picture);
    deformation = prepareDeformation(rig);
    const skin = precomputeJointedSkin(deformation.mesh, rig.mesh, rig.skeleton, deformation.hierarchy);
    // A click on char1's left forearm near the hand: the pivot is the elbow; −90° turns it into the belly.
    posed = turnPartSmoothly(rig, deformation, 60, 303, -Math.PI / 2, skin).vertices;
    const rest = deformation.mesh.vertices;
    inkVertices = [];
    for (let v = 0; v < rest.length / 2; v++) {
      const moved = Math.hypot(posed[2 * v] - rest[2 * v], posed[2 * v + 1] - rest[2 * v + 1]);
      if (moved > 60 && luma(picture, rest[2 * v], rest[2 * v + 1]) < 80) inkVertices.push(v);
    }
  }, 60_000);

  it('the set-up: the body under the forearm moved, though by far less (what put it in the moved layer)', () => {
    expect(inkVertices.length).toBeGreaterThan(20);
    const displacement = rankMovedTriangles(deformation.mesh.vertices, posed, deformation.mesh.triangles);
    const movedALittle = displacement.filter((d) => d > 0 && d < 10).length;
    expect(movedALittle).toBeGreaterThan(100);
  });

  it('hone pose (posePicture): the forearm\'s ink lands where the pose takes it', () => {
    const out = posePicture(picture, rig.mask!, deformation.mesh.vertices, posed, deformation.mesh.triangles);
    const dark = inkVertices.filter((v) => luma(out, posed[2 * v], posed[2 * v + 1]) < 110).length;
    // Before: 30 of the 89 (the belly's paper showed over the rest); now all.
    console.log(`posePicture: ${dark} of ${inkVertices.length} ink vertices dark`);
    expect(dark / inkVertices.length).toBeGreaterThan(0.9);
  });

  it('export (renderFrame): the same', () => {
    const layout = { width: picture.width, height: picture.height, scale: 1, offsetX: 0, offsetY: 0 };
    const out = renderFrame(cutoutTexture(picture, rig.mask!), deformation.mesh.vertices, posed, deformation.mesh.triangles, layout, { background: [255, 255, 255] });
    const dark = inkVertices.filter((v) => luma(out, posed[2 * v], posed[2 * v + 1]) < 110).length;
    console.log(`renderFrame: ${dark} of ${inkVertices.length} ink vertices dark`);
    expect(dark / inkVertices.length).toBeGreaterThan(0.9);
  });
});
