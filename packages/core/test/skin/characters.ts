// Test-only: the shared characters, each built once per test file (buildRig, refineMesh, hierarchy, weights).
import { loadPicture, drawingPath, kenneyPath, drawingNames, kenneyNames } from '../helpers/loadPicture.ts';
import { buildRig, type Rig } from '../../src/pipeline/buildRig.ts';
import type { Picture } from '../../src/types.ts';
import { refineMesh, type DeformationMesh } from '../../src/refine/refineMesh.ts';
import { buildBoneHierarchy, type BoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { computeSkinWeights, type SkinWeights } from '../../src/skin/computeSkinWeights.ts';

export interface Character {
  readonly name: string;
  readonly picture: Picture;
  readonly rig: Rig;
  readonly mesh: DeformationMesh;
  readonly hierarchy: BoneHierarchy;
  readonly weights: SkinWeights;
}

/** Every shared character: the four drawings and the kenney sprites. */
export const characterNames: readonly string[] = [...drawingNames, ...kenneyNames];

export async function loadCharacter(name: string): Promise<Character> {
  const picture = await loadPicture(name.startsWith('char') ? drawingPath(name, 'texture.png') : kenneyPath(name));
  const rig = buildRig(picture, { holes: false });
  const mesh = refineMesh(rig.mesh);
  const hierarchy = buildBoneHierarchy(rig.skeleton);
  const weights = computeSkinWeights(mesh, rig.mesh, rig.skeleton, hierarchy);
  return { name, picture, rig, mesh, hierarchy, weights };
}
