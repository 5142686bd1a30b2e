// computeMask keeping several pieces: specks below minPieceArea of the largest piece are dropped.
import { describe, it, expect } from 'vitest';
import { computeMask } from '../../src/mask/computeMask.ts';
import { labelComponents } from '../../src/mask/labelComponents.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';

const shapes: Capsule[] = [
  [80, 60, 80, 200, 30], // 60 × 200: about 10 000 px
  [200, 80, 200, 160, 20], // about 4 500 px
  [250, 250, 250, 250, 5], // about 80 px: under 2 % of the largest
];

const pieceAreas = (data: Uint8Array) => Array.from(labelComponents(data, 300, 300, 1, 8).areas).sort((a, b) => b - a);

describe('computeMask with keepPieces', () => {
  for (const [name, paper] of [['alpha', [0, 0, 0, 0]], ['background', [255, 255, 255, 255]]] as const) {
    it(`${name}: the largest piece only by default; with keepPieces every piece but the speck`, () => {
      const picture = paintShapes({ width: 300, height: 300, capsules: shapes, paper });
      const one = computeMask(picture);
      expect(one.method).toBe(name);
      expect(pieceAreas(one.mask.data)).toHaveLength(1);
      const kept = pieceAreas(computeMask(picture, { keepPieces: true }).mask.data);
      expect(kept).toHaveLength(2);
      expect(kept[0]).toBe(pieceAreas(one.mask.data)[0]);
      expect(pieceAreas(computeMask(picture, { keepPieces: true, minPieceArea: 0 }).mask.data)).toHaveLength(3);
      expect(pieceAreas(computeMask(picture, { keepPieces: true, minPieceArea: 0.9 }).mask.data)).toHaveLength(1);
    });
  }

  it('refuses a minPieceArea that is not a finite number >= 0', () => {
    const picture = paintShapes({ width: 300, height: 300, capsules: shapes });
    expect(() => computeMask(picture, { keepPieces: true, minPieceArea: Number.NaN })).toThrow(/minPieceArea/);
  });
});
