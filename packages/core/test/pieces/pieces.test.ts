// Several pieces posed together: merged into one mesh, the piece under a click picked, attached pieces follow their bone.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { buildRig, type Rig } from '../../src/pipeline/buildRig.ts';
import { attachPiece } from '../../src/pipeline/attachPiece.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { posePicture } from '../../src/render/posePicture.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { mergePieces } from '../../src/pieces/mergePieces.ts';
import { pickPiecePart } from '../../src/pieces/pickPiecePart.ts';
import { posePieces } from '../../src/pieces/posePieces.ts';
import { isHoneError } from '../../src/errors.ts';
import type { Picture } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import { kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

// A stick figure (the main piece), a hat floating above its head (a second piece) and a speck of dust.
const figure: Capsule[] = [
  [120, 90, 120, 200, 22], [120, 70, 120, 70, 26], [120, 130, 60, 180, 9], [120, 130, 180, 180, 9],
  [120, 200, 95, 285, 10], [120, 200, 145, 285, 10],
];
const hat: Capsule = [95, 28, 145, 28, 10];
const speck: Capsule = [20, 20, 20, 20, 2];
const picture = paintShapes({ width: 240, height: 300, capsules: [...figure, hat, speck] });
const rig = buildRig(picture, { pieces: true });
const withHat: Rig = { ...rig, attachments: [attachPiece(rig, 1, 0, -1)] };
const HEAD = [120, 60] as const;
const HAT = [120, 28] as const;
const LEFT_HAND = [66, 175] as const;

function ink(p: Picture, x: number, y: number): boolean {
  return p.data[4 * (Math.round(y) * p.width + Math.round(x))] < 128;
}

/** The largest distance any vertex of piece p moved. */
function pieceMove(posed: ReturnType<typeof posePieces>, p: number): number {
  let most = 0;
  for (let v = posed.merged.vertexStarts[p]; v < posed.merged.vertexStarts[p + 1]; v++) {
    most = Math.max(most, Math.hypot(posed.deformed[2 * v] - posed.rest[2 * v], posed.deformed[2 * v + 1] - posed.rest[2 * v + 1]));
  }
  return most;
}

describe('mergePieces', () => {
  it('one piece merges to itself', () => {
    const merged = mergePieces([rig.pieces[0]]);
    expect(merged.mesh.vertices).toEqual(rig.mesh.vertices);
    expect(merged.mesh.triangles).toEqual(rig.mesh.triangles);
    expect(merged.mesh.neighbors).toEqual(rig.mesh.neighbors);
    expect(merged.skeleton.bones).toEqual(rig.skeleton.bones);
    expect(merged.skeleton.bonePathStarts).toEqual(rig.skeleton.bonePathStarts);
    expect(merged.axis.edges).toEqual(rig.axis.edges);
  });

  it('several pieces: ids shifted, every neighbour and joint triangle stays in its piece, each piece a valid CDT', () => {
    const merged = mergePieces(rig.pieces);
    expect(rig.pieces).toHaveLength(2); // the speck is dropped
    const { mesh, trianglePiece, jointPiece, skeleton } = merged;
    expect(trianglePiece.length).toBe(mesh.triangles.length / 3);
    for (let t = 0; t < trianglePiece.length; t++) {
      for (let k = 0; k < 3; k++) {
        const n = mesh.neighbors[3 * t + k];
        if (n >= 0) expect(trianglePiece[n]).toBe(trianglePiece[t]);
        const v = mesh.triangles[3 * t + k];
        expect(v >= merged.vertexStarts[trianglePiece[t]] && v < merged.vertexStarts[trianglePiece[t] + 1]).toBe(true);
      }
    }
    for (let j = 0; j < jointPiece.length; j++) {
      if (skeleton.jointTriangles[j] >= 0) expect(trianglePiece[skeleton.jointTriangles[j]]).toBe(jointPiece[j]);
    }
    for (let k = 0; k < skeleton.bones.length >> 1; k++) expect(jointPiece[skeleton.bones[2 * k]]).toBe(jointPiece[skeleton.bones[2 * k + 1]]);
    for (let p = 0; p < rig.pieces.length; p++) {
      const piece = rig.pieces[p];
      expect(checkTriMesh(piece.mesh, piece.polygon, piece.holes)).toEqual([]);
      const own = mesh.triangles.subarray(3 * merged.triangleStarts[p], 3 * merged.triangleStarts[p + 1]);
      expect(Array.from(own, (v) => v - merged.vertexStarts[p])).toEqual(Array.from(piece.mesh.triangles));
    }
  });

  it('refuses no piece', () => {
    expect(() => mergePieces([])).toThrow(/no piece/);
  });
});

describe('pickPiecePart', () => {
  const merged = mergePieces(rig.pieces);
  it('a click on the hat picks a bone of the hat, its region all hat; a click on the body is pickPart on the body', () => {
    const onHat = pickPiecePart(merged, HAT[0] + 18, HAT[1]);
    expect(onHat.piece).toBe(1);
    expect(onHat.bone).toBeGreaterThanOrEqual(merged.boneStarts[1]);
    expect(onHat.triangles.length).toBeGreaterThan(0);
    for (const t of onHat.triangles) expect(merged.trianglePiece[t]).toBe(1);
    const onHand = pickPiecePart(merged, ...LEFT_HAND);
    const plain = pickPart(rig.skeleton, rig.mesh, ...LEFT_HAND);
    expect(onHand).toEqual({ ...plain, piece: 0 });
  });

  it('property: any click inside a piece picks that piece, and the region never leaves it', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 239 }), fc.integer({ min: 0, max: 299 }), (x, y) => {
        const part = pickPiecePart(merged, x, y);
        for (const t of part.triangles) expect(merged.trianglePiece[t]).toBe(part.piece);
        // Inside the hat capsule (a margin in from its edge, where the polygon surely covers it): the hat.
        if (Math.abs(y - hat[1]) < hat[4] - 2 && x >= hat[0] && x <= hat[2]) expect(part.piece).toBe(1);
        if (Math.abs(x - 120) < 15 && y > 60 && y < 200) expect(part.piece).toBe(0);
      }),
      { numRuns: 60 },
    );
  });
});

describe('posePieces', () => {
  it('no attachment: turning the head leaves the hat still; turning the hat leaves the body still', () => {
    const head = posePieces(rig, ...HEAD, Math.PI / 6);
    expect(head.part.piece).toBe(0);
    expect(pieceMove(head, 0)).toBeGreaterThan(10);
    expect(pieceMove(head, 1)).toBe(0);
    const hatTurn = posePieces(rig, HAT[0] + 18, HAT[1], Math.PI / 4);
    expect(hatTurn.part.piece).toBe(1);
    expect(pieceMove(hatTurn, 0)).toBe(0);
    expect(pieceMove(hatTurn, 1)).toBeGreaterThan(5);
  });

  it('hat attached to the head bone: it follows the head rigidly (same turn about the same pivot), not the arm', () => {
    expect(withHat.attachments[0]).toMatchObject({ piece: 1, target: 0 });
    const angle = Math.PI / 6;
    const posed = posePieces(withHat, ...HEAD, angle);
    expect(Array.from(posed.followed)).toEqual([0, 1]);
    const px = posed.merged.skeleton.joints[2 * posed.part.pivotJoint];
    const py = posed.merged.skeleton.joints[2 * posed.part.pivotJoint + 1];
    for (let v = posed.merged.vertexStarts[1]; v < posed.merged.vertexStarts[2]; v++) {
      const dx = posed.rest[2 * v] - px;
      const dy = posed.rest[2 * v + 1] - py;
      expect(posed.deformed[2 * v]).toBeCloseTo(px + Math.cos(angle) * dx - Math.sin(angle) * dy, 9);
      expect(posed.deformed[2 * v + 1]).toBeCloseTo(py + Math.sin(angle) * dx + Math.cos(angle) * dy, 9);
    }
    const arm = posePieces(withHat, ...LEFT_HAND, angle);
    expect(pieceMove(arm, 0)).toBeGreaterThan(5);
    expect(pieceMove(arm, 1)).toBe(0);
  });

  it('metamorphic: turning by 0 leaves every piece at rest, attached or not', () => {
    for (const r of [rig, withHat]) {
      const posed = posePieces(r, ...HEAD, 0);
      expect(Array.from(posed.deformed)).toEqual(Array.from(posed.rest));
    }
  });

  it('chains: the speck (kept with minPieceArea 0) attached to the hat follows the head through the hat', () => {
    const all = buildRig(picture, { pieces: true, minPieceArea: 0 });
    expect(all.pieces).toHaveLength(3);
    const chain: Rig = { ...all, attachments: [attachPiece(all, 2, 1, -1), attachPiece(all, 1, 0, -1)] };
    const posed = posePieces(chain, ...HEAD, Math.PI / 6);
    expect(Array.from(posed.followed)).toEqual([0, 1, 1]);
    expect(pieceMove(posed, 2)).toBeGreaterThan(5);
  });

  it('rendered: the hat leaves its place (paper there now) and sits on the turned head', () => {
    const angle = Math.PI / 6;
    const posed = posePieces(withHat, ...HEAD, angle);
    const out = posePicture(picture, rig.piecesMask!, posed.rest, posed.deformed, posed.triangles);
    const px = posed.merged.skeleton.joints[2 * posed.part.pivotJoint];
    const py = posed.merged.skeleton.joints[2 * posed.part.pivotJoint + 1];
    const [hx, hy] = [HAT[0] - 20, HAT[1]];
    expect(ink(picture, hx, hy)).toBe(true);
    expect(ink(out, hx, hy)).toBe(false);
    const turned = [px + Math.cos(angle) * (hx - px) - Math.sin(angle) * (hy - py), py + Math.sin(angle) * (hx - px) + Math.cos(angle) * (hy - py)];
    expect(ink(out, turned[0], turned[1])).toBe(true);
    // Without the attachment the hat stays where it was.
    const still = posePieces(rig, ...HEAD, angle);
    expect(ink(posePicture(picture, rig.piecesMask!, still.rest, still.deformed, still.triangles), hx, hy)).toBe(true);
    // The speck is no piece: its pixels stay.
    expect(ink(out, speck[0], speck[1])).toBe(true);
  });

  it('refuses a bad attachment and a bad angle with HoneError codes', () => {
    const bad = { ...rig, attachments: [{ piece: 5, target: 0, bone: 0, x: 0, y: 0 }] };
    const code = (run: () => unknown) => {
      try {
        run();
      } catch (e) {
        return isHoneError(e) ? e.code : 'other';
      }
      return '';
    };
    expect(code(() => posePieces(bad, ...HEAD, 1))).toBe('BAD_ARGUMENT');
    expect(code(() => posePieces(rig, ...HEAD, Number.NaN))).toBe('BAD_ARGUMENT');
    expect(code(() => posePieces(rig, Number.NaN, 0, 1))).toBe('BAD_COORDINATES');
  });
});

describe('real sprite with a separate hat', () => {
  it('kenney player_stand with a hat painted above its head: two pieces; the hat follows the head bone', async () => {
    const sprite = await loadPicture(kenneyPath('player_stand'));
    const { width, height } = sprite;
    // The sprite on a taller transparent canvas, a hat 14 px above its topmost pixel.
    const top = 40;
    const data = new Uint8Array(width * (height + top) * 4);
    data.set(sprite.data, width * top * 4);
    let first = height;
    let sumX = 0, count = 0;
    for (let y = 0; y < height && first === height; y++) for (let x = 0; x < width; x++) if (sprite.data[4 * (y * width + x) + 3] > 128) (first = y), (sumX += x), count++;
    const cx = Math.round(sumX / count);
    const hatLeft = Math.min(width - 38, Math.max(1, cx - 18)); // inside the frame (no wrap into the next row)
    for (let y = top + first - 24; y < top + first - 14; y++) for (let x = hatLeft; x <= hatLeft + 36; x++) data.set([40, 90, 200, 255], 4 * (y * width + x));
    const composite = { width, height: height + top, data };
    const r = buildRig(composite, { pieces: true });
    expect(r.pieces).toHaveLength(2);
    const attached: Rig = { ...r, attachments: [attachPiece(r, 1, 0, -1)] };
    // Click the head just below the hat: the head turns, the hat goes with it.
    const posed = posePieces(attached, cx, top + first + 12, Math.PI / 8);
    expect(posed.part.piece).toBe(0);
    expect(pieceMove(posed, 0)).toBeGreaterThan(3);
    expect(Array.from(posed.followed)).toEqual([0, 1]);
    // A foot: the hat stays.
    const foot = posePieces(attached, cx - 10, top + height - 5, Math.PI / 8);
    expect(Array.from(foot.followed)).toEqual([0, 0]);
  });
});
