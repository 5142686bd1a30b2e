// Several pieces: specks dropped, each remaining piece rigged on its own, pieces attached to bones of others.
import { describe, it, expect } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { attachPiece } from '../../src/pipeline/attachPiece.ts';
import { rigToJson } from '../../src/io/rigToJson.ts';
import { rigFromJson } from '../../src/io/rigFromJson.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import { codeOf } from '../helpers/codeOf.ts';

// A body with two arms (the main piece), a detached sword (a second piece) and a speck of dust.
const body: Capsule[] = [
  [100, 60, 100, 200, 26],
  [100, 100, 40, 150, 10],
  [100, 100, 160, 150, 10],
];
const sword: Capsule = [220, 60, 250, 190, 9];
const speck: Capsule = [30, 260, 30, 260, 3];
const picture = paintShapes({ width: 300, height: 300, capsules: [...body, sword, speck] });

describe('buildRig with pieces', () => {
  it('by default: the main piece only, as one entry of `pieces` holding the top-level fields', () => {
    const rig = buildRig(picture);
    expect(rig.pieces).toHaveLength(1);
    expect(rig.pieces[0].skeleton).toBe(rig.skeleton);
    expect(rig.pieces[0].mesh).toBe(rig.mesh);
    expect(rig.attachments).toEqual([]);
  });

  it('with pieces: the body and the sword, each with its own CDT and skeleton; the speck is dropped', () => {
    const rig = buildRig(picture, { pieces: true });
    expect(rig.pieces).toHaveLength(2);
    const [main, other] = rig.pieces;
    expect(main.area).toBeGreaterThan(other.area);
    // The top level is the main piece, unchanged from a rig without pieces.
    expect(rig.skeleton).toBe(main.skeleton);
    expect(Array.from(rig.polygon.points)).toEqual(Array.from(buildRig(picture).polygon.points));
    for (const piece of rig.pieces) {
      expect(checkTriMesh(piece.mesh, piece.polygon, piece.holes)).toEqual([]);
      expect(checkSkeleton(piece.skeleton, { axis: piece.axis, mesh: piece.mesh })).toEqual([]);
    }
    // The sword's skeleton lies on the sword, the body's on the body.
    for (let j = 0; j < other.skeleton.joints.length; j += 2) expect(other.skeleton.joints[j]).toBeGreaterThan(200);
    for (let j = 0; j < main.skeleton.joints.length; j += 2) expect(main.skeleton.joints[j]).toBeLessThan(180);
    // The mask of the rig is the main piece's: nothing of the sword in it.
    let swordPixels = 0;
    for (let y = 0; y < 300; y++) for (let x = 200; x < 300; x++) swordPixels += rig.mask!.data[y * 300 + x];
    expect(swordPixels).toBe(0);
  });

  it('minPieceArea decides what a speck is: 0 keeps the speck as a third piece', () => {
    const rig = buildRig(picture, { pieces: true, minPieceArea: 0 });
    expect(rig.pieces).toHaveLength(3);
    expect(rig.pieces[2].area).toBeLessThan(40);
    // Above the sword's share of the body's area, only the body is left.
    const ratio = rig.pieces[1].area / rig.pieces[0].area;
    expect(buildRig(picture, { pieces: true, minPieceArea: ratio * 1.5 }).pieces).toHaveLength(1);
  });

  it('attachPiece hangs the sword on a bone of the body; bad indices are refused', () => {
    const rig = buildRig(picture, { pieces: true });
    const nearest = attachPiece(rig, 1, 0, -1);
    expect(nearest).toMatchObject({ piece: 1, target: 0 });
    const { joints, bones } = rig.skeleton;
    // The anchor lies on the chosen bone, and that bone is the right arm's (the one pointing at the sword).
    const [a, b] = [bones[2 * nearest.bone], bones[2 * nearest.bone + 1]];
    const cross = (joints[2 * b] - joints[2 * a]) * (nearest.y - joints[2 * a + 1]) - (joints[2 * b + 1] - joints[2 * a + 1]) * (nearest.x - joints[2 * a]);
    expect(Math.abs(cross) / Math.hypot(joints[2 * b] - joints[2 * a], joints[2 * b + 1] - joints[2 * a + 1])).toBeLessThan(1e-9);
    expect(Math.max(joints[2 * a], joints[2 * b])).toBeGreaterThan(140);
    expect(attachPiece(rig, 1, 0, 0)).toMatchObject({ piece: 1, target: 0, bone: 0 });
    expect(codeOf(() => attachPiece(rig, 1, 1, 0))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => attachPiece(rig, 2, 0, 0))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => attachPiece(rig, 1, 0, 999))).toBe('BAD_ARGUMENT');
  });

  it('the hone-rig JSON keeps the top level and adds `pieces` and `attachments`; it reads back and picks', () => {
    const built = buildRig(picture, { pieces: true });
    const rig = { ...built, attachments: [attachPiece(built, 1, 0, -1)] };
    const json = rigToJson(rig);
    const plain = rigToJson(buildRig(picture));
    for (const key of ['contour', 'holes', 'triangulation', 'axis', 'skeleton'] as const) expect(json[key]).toEqual(plain[key]);
    expect(plain.pieces).toBeUndefined();
    expect(json.pieces).toHaveLength(1);
    expect(Object.keys(json.pieces![0]).sort()).toEqual(['axis', 'contour', 'holes', 'loopCuts', 'skeleton', 'triangulation']);
    expect(json.attachments).toEqual([{ piece: 1, target: 0, bone: rig.attachments[0].bone, anchor: [expect.any(Number), expect.any(Number)] }]);
    const loaded = rigFromJson(JSON.parse(JSON.stringify(json)));
    expect(loaded.pieces).toHaveLength(2);
    expect(loaded.pieces[1].mesh.triangles.length).toBe(built.pieces[1].mesh.triangles.length);
    const sword = loaded.pieces[1];
    const part = pickPart(sword.skeleton, sword.mesh, 245, 170);
    expect(part.triangles.length).toBeGreaterThan(0);
  });
});
