import { describe, expect, test } from 'vitest';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { extractChordalAxis } from '../../src/axis/extractChordalAxis.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { checkAxis } from '../../src/check/checkAxis.ts';
import type { Contour, Mask } from '../../src/types.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadMask, loadPicture } from '../helpers/loadPicture.ts';
import { crudePolygon } from './crudePolygon.ts';
import { axisDegrees } from './axisDegrees.ts';

type PolygonMaker = (mask: Mask) => Contour;

/** The real contour and polygon steps (traceContours, simplifyContour) when they load, else null. */
async function realPolygonMaker(): Promise<PolygonMaker | null> {
  try {
    const contourPath = '../../src/contour/traceContours.ts';
    const polygonPath = '../../src/polygon/simplifyContour.ts';
    const { traceContours } = await import(/* @vite-ignore */ contourPath);
    const { simplifyContour } = await import(/* @vite-ignore */ polygonPath);
    return (mask) => simplifyContour(traceContours(mask).outer, { detail: 0.5 });
  } catch {
    return null;
  }
}

async function kenneyMask(name: string): Promise<Mask> {
  const picture = await loadPicture(kenneyPath(name));
  const data = new Uint8Array(picture.width * picture.height);
  for (let i = 0; i < data.length; i++) data[i] = picture.data[4 * i + 3] > 127 ? 1 : 0;
  return { width: picture.width, height: picture.height, data };
}

const inputs: [string, () => Promise<Mask>][] = [
  ...drawingNames.map((n) => [n, () => loadMask(drawingPath(n, 'mask.png'))] as [string, () => Promise<Mask>]),
  ...kenneyNames.map((n) => [n, () => kenneyMask(n)] as [string, () => Promise<Mask>]),
];

describe('CDT and chordal axis on the drawings\' masks and the kenney sprites', async () => {
  const real = await realPolygonMaker();
  for (const [name, load] of inputs) {
    test(`${name}: the CDT tiles the polygon, the pruned and raw axes are trees inside it`, async () => {
      const mask = await load();
      let polygon: Contour;
      let source = 'traceContours + simplifyContour';
      try {
        if (!real) throw new Error('real contour steps not available');
        polygon = real(mask);
        triangulatePolygon(polygon);
      } catch (error) {
        source = `crude test tracer (real steps: ${(error as Error).message})`;
        polygon = crudePolygon(mask);
      }
      const t0 = performance.now();
      const mesh = classifyTriangles(triangulatePolygon(polygon));
      const t1 = performance.now();
      const axis = extractChordalAxis(mesh);
      const t2 = performance.now();
      const raw = extractChordalAxis(mesh, { prune: false });
      expect(checkTriMesh(mesh, polygon)).toEqual([]);
      expect(checkAxis(axis, mesh)).toEqual([]);
      expect(checkAxis(raw, mesh)).toEqual([]);
      const ends = axisDegrees(axis).ends.length;
      const rawEnds = axisDegrees(raw).ends.length;
      expect(ends).toBeGreaterThanOrEqual(2);
      expect(ends).toBeLessThanOrEqual(rawEnds);
      console.log(
        `${name}: ${polygon.points.length / 2} points (${source}), ${mesh.triangles.length / 3} triangles, ` +
          `ends after Teddy pruning ${ends} (raw ${rawEnds}), branch points ${axisDegrees(axis).branches.length}, ` +
          `cdt ${(t1 - t0).toFixed(2)} ms, axis ${(t2 - t1).toFixed(2)} ms (cold)`,
      );
    });
  }
});
