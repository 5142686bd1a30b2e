import { loadPicture, drawingPath } from '../test/helpers/loadPicture.ts';
import { buildRig } from '../src/pipeline/buildRig.ts';
import { refineMesh } from '../src/refine/refineMesh.ts';
import { buildBoneHierarchy } from '../src/hierarchy/buildBoneHierarchy.ts';
import { computeSkinWeights } from '../src/skin/computeSkinWeights.ts';
import { precomputeJointedSkin } from '../src/skin/precomputeJointedSkin.ts';
import { labelSkinParts } from '../src/skin/labelSkinParts.ts';
const rig = buildRig(await loadPicture(drawingPath('char1', 'texture.png')));
const mesh = refineMesh(rig.mesh, { density: 0.93 });
const h = buildBoneHierarchy(rig.skeleton);
for (let r = 0; r < 3; r++) {
  let t = performance.now(); computeSkinWeights(mesh, rig.mesh, rig.skeleton, h); const a = performance.now() - t;
  t = performance.now(); precomputeJointedSkin(mesh, rig.mesh, rig.skeleton, h); const b = performance.now() - t;
  t = performance.now(); labelSkinParts(mesh, rig.mesh, rig.skeleton, h); const c = performance.now() - t;
  console.log(mesh.vertices.length / 2, 'smooth', a.toFixed(1), 'jointed', b.toFixed(1), 'labels', c.toFixed(1));
}
