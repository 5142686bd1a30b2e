// Attached pieces in a bone hierarchy: link bones (linkPieces), the forest (buildPiecesHierarchy), its regions
// (labelPieceRegions); forward kinematics then carries an attached hat with the head bone.
import { describe, it, expect } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { attachPiece } from '../../src/pipeline/attachPiece.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { labelBoneRegions } from '../../src/skin/labelBoneRegions.ts';
import { mergePieces } from '../../src/pieces/mergePieces.ts';
import { linkPieces } from '../../src/pieces/linkPieces.ts';
import { buildPiecesHierarchy } from '../../src/pieces/buildPiecesHierarchy.ts';
import { labelPieceRegions } from '../../src/pieces/labelPieceRegions.ts';
import { pickPiecePart } from '../../src/pieces/pickPiecePart.ts';
import { paintShapes } from '../helpers/paintShapes.ts';
import { codeOf } from '../helpers/codeOf.ts';

const picture = paintShapes({
  width: 240, height: 300,
  capsules: [
    [120, 90, 120, 200, 22], [120, 70, 120, 70, 26], [120, 130, 60, 180, 9], [120, 130, 180, 180, 9],
    [120, 200, 95, 285, 10], [120, 200, 145, 285, 10], [95, 28, 145, 28, 10], [20, 20, 20, 20, 2],
  ],
});
const rig = buildRig(picture, { pieces: true, minPieceArea: 0 }); // body, hat, speck
const merged = mergePieces(rig.pieces);
const hatLink = attachPiece(rig, 1, 0, -1);
const links = [{ piece: 1, bone: hatLink.bone, x: hatLink.x, y: hatLink.y }];
const linked = linkPieces(merged.skeleton, merged, links);
const own = merged.boneStarts[3];

describe('linkPieces', () => {
  it('appends one bone from the head bone to the hat joint nearest the anchor, paths empty', () => {
    expect(linked.bones.length / 2).toBe(own + 1);
    expect(Array.from(linked.bones.subarray(0, 2 * own))).toEqual(Array.from(merged.skeleton.bones));
    const [a, r] = [linked.bones[2 * own], linked.bones[2 * own + 1]];
    expect([merged.skeleton.bones[2 * hatLink.bone], merged.skeleton.bones[2 * hatLink.bone + 1]]).toContain(a);
    expect(merged.jointPiece[r]).toBe(1);
    expect(linked.bonePathStarts[own + 1]).toBe(linked.bonePathStarts[own]);
    // Relinking from the linked skeleton replaces the links rather than stacking them.
    expect(linkPieces(linked, merged, links).bones).toEqual(linked.bones);
  });

  it('refuses a piece on its own bone, a piece twice and ids out of range', () => {
    const hatBone = merged.boneStarts[1];
    expect(codeOf(() => linkPieces(merged.skeleton, merged, [{ piece: 1, bone: hatBone, x: 0, y: 0 }]))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => linkPieces(merged.skeleton, merged, [...links, ...links]))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => linkPieces(merged.skeleton, merged, [{ piece: 7, bone: 0, x: 0, y: 0 }]))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => linkPieces(merged.skeleton, merged, [{ piece: 1, bone: own, x: 0, y: 0 }]))).toBe('BAD_ARGUMENT');
  });
});

describe('buildPiecesHierarchy', () => {
  it('a forest: every bone once, parents first; the body as buildBoneHierarchy has it; the hat hangs on the head bone', () => {
    const h = buildPiecesHierarchy(linked, merged, [hatLink.bone]);
    expect(Array.from(h.order).sort((a, b) => a - b)).toEqual(Array.from({ length: own + 1 }, (_, k) => k));
    const at = new Map(Array.from(h.order, (k, i) => [k, i]));
    for (const k of h.order) if (h.boneParent[k] >= 0) expect(at.get(h.boneParent[k])!).toBeLessThan(at.get(k)!);
    const body = buildBoneHierarchy(rig.pieces[0].skeleton);
    expect(h.root).toBe(body.root);
    expect(Array.from(h.boneParent.subarray(0, merged.boneStarts[1]))).toEqual(Array.from(body.boneParent));
    expect(h.boneParent[own]).toBe(hatLink.bone);
    expect(h.jointBone[h.boneTail[own]]).toBe(own);
    for (let k = merged.boneStarts[1]; k < merged.boneStarts[2]; k++) {
      let up = k;
      while (h.boneParent[up] >= 0 && up !== own) up = h.boneParent[up];
      expect(up).toBe(own);
    }
    // The unattached speck hangs from nothing.
    for (let k = merged.boneStarts[2]; k < merged.boneStarts[3]; k++) if (h.boneHead[k] === h.boneHead[merged.boneStarts[2]]) expect(h.boneParent[k]).toBe(-1);
  });

  it('forward kinematics: turning the head bone carries every hat joint about the head bone\'s pivot', () => {
    const h = buildPiecesHierarchy(linked, merged, [hatLink.bone]);
    const angles = new Float64Array(own + 1);
    const angle = 0.6;
    angles[hatLink.bone] = angle;
    const posed = poseSkeleton(h, linked.joints, { angles }).joints;
    const c = h.boneHead[hatLink.bone];
    const [cx, cy] = [linked.joints[2 * c], linked.joints[2 * c + 1]];
    for (let j = merged.jointStarts[1]; j < merged.jointStarts[2]; j++) {
      const dx = linked.joints[2 * j] - cx, dy = linked.joints[2 * j + 1] - cy;
      expect(posed[2 * j]).toBeCloseTo(cx + Math.cos(angle) * dx - Math.sin(angle) * dy, 9);
      expect(posed[2 * j + 1]).toBeCloseTo(cy + Math.sin(angle) * dx + Math.cos(angle) * dy, 9);
    }
    // The speck is not attached: it stays.
    for (let j = merged.jointStarts[2]; j < merged.jointStarts[3]; j++) expect(posed[2 * j]).toBe(linked.joints[2 * j]);
  });

  it('a root in another piece makes that piece the root one; attachment cycles are refused', () => {
    const hatJoint = merged.jointStarts[1];
    expect(buildPiecesHierarchy(merged.skeleton, merged, [], hatJoint).root).toBe(hatJoint);
    const bodyToHat = linkPieces(merged.skeleton, merged, [...links, { piece: 0, bone: merged.boneStarts[1], x: 120, y: 28 }]);
    expect(codeOf(() => buildPiecesHierarchy(bodyToHat, merged, [hatLink.bone, merged.boneStarts[1]]))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => buildPiecesHierarchy(linked, merged, []))).toBe('BAD_ARGUMENT');
  });
});

describe('labelPieceRegions', () => {
  it('the body as labelBoneRegions labels it; every hat triangle to a hat bone or the link; the speck as on its own', () => {
    const h = buildPiecesHierarchy(linked, merged, [hatLink.bone]);
    const labels = labelPieceRegions(merged.mesh, linked, h, merged.trianglePiece, own);
    const body = labelBoneRegions(rig.pieces[0].mesh, rig.pieces[0].skeleton, buildBoneHierarchy(rig.pieces[0].skeleton));
    expect(Array.from(labels.subarray(0, merged.triangleStarts[1]))).toEqual(Array.from(body));
    for (let t = merged.triangleStarts[1]; t < merged.triangleStarts[2]; t++) {
      expect(labels[t] === own || (labels[t] >= merged.boneStarts[1] && labels[t] < merged.boneStarts[2])).toBe(true);
    }
    expect(Array.from(labels.subarray(merged.triangleStarts[1], merged.triangleStarts[2]))).toContain(own);
    const unlinked = labelPieceRegions(merged.mesh, merged.skeleton, buildPiecesHierarchy(merged.skeleton, merged, []), merged.trianglePiece, own);
    for (let t = merged.triangleStarts[1]; t < merged.triangleStarts[2]; t++) expect(unlinked[t]).not.toBe(own);
  });
});

describe('pickPiecePart with a hierarchy', () => {
  it('on a piece away from the root, the pivot is always the bone\'s head (where the piece hangs); on the body, the paper\'s pick', () => {
    const h = buildPiecesHierarchy(linked, merged, [hatLink.bone]);
    const view = { ...merged, skeleton: linked };
    const hatBone = merged.boneStarts[1];
    for (const x of [98, 105, 120, 135, 142]) {
      const plain = pickPiecePart(view, x, 28);
      const oriented = pickPiecePart(view, x, 28, { hierarchy: h });
      expect(oriented.piece).toBe(1);
      expect(oriented.bone).toBe(hatBone);
      expect(oriented.pivotJoint).toBe(h.boneHead[hatBone]);
      if (plain.pivotJoint === h.boneHead[hatBone]) expect(oriented).toEqual(plain);
      else expect(oriented.tipJoint).toBe(plain.pivotJoint);
      expect(oriented.triangles.length).toBeGreaterThan(0);
    }
    // The body keeps the paper's pick whichever way the bone points.
    for (const [x, y] of [[66, 175], [120, 110], [120, 190]]) {
      expect(pickPiecePart(view, x, y, { hierarchy: h })).toEqual(pickPiecePart(view, x, y));
    }
  });
});
