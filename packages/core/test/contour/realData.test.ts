import { describe, expect, it } from 'vitest';
import { traceContours } from '../../src/contour/traceContours.ts';
import { checkContour } from '../../src/check/checkContour.ts';
import { checkHoleContour } from '../../src/check/checkHoleContour.ts';
import { signedArea } from '../../src/math/polygonArea.ts';
import { drawingNames, drawingPath, kenneyNames, loadMask } from '../helpers/loadPicture.ts';
import { kenneyMask } from './kenneyMask.ts';

const withHoles = new Set(['adventurer_jump', 'player_walk1', 'soldier_walk1']);

describe('traceContours on real pictures', () => {
  it.each(kenneyNames)('kenney %s: outer and holes pass the brute-force boundary check', async (name) => {
    const mask = await kenneyMask(name);
    const { outer, holes } = traceContours(mask);
    expect(checkContour(mask, outer)).toEqual([]);
    for (const hole of holes) expect(checkHoleContour(mask, hole)).toEqual([]);
    expect(holes.length).toBe(withHoles.has(name) ? 1 : 0);
    expect(signedArea(outer.points)).toBeGreaterThan(0);
  });

  it.each(drawingNames)('drawing %s: mask.png passes the brute-force boundary check', async (name) => {
    const mask = await loadMask(drawingPath(name, 'mask.png'));
    const { outer, holes } = traceContours(mask);
    expect(checkContour(mask, outer)).toEqual([]);
    for (const hole of holes) expect(checkHoleContour(mask, hole)).toEqual([]);
    expect(outer.points.length / 2).toBeGreaterThan(1000);
  });
});
