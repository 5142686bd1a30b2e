import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import Delaunator from 'delaunator';
import { renderMesh } from '../../src/render/renderMesh.ts';
import type { Picture } from '../../src/types.ts';
import { insidePolygon, meshFromPolygon, resample, stickFigure } from '../pick/meshHelpers.ts';

/** A picture whose every pixel is a pseudo-random colour; alpha from `alpha(i)`. */
function noise(width: number, height: number, alpha: (i: number) => number, seed = 1): Picture {
  const data = new Uint8Array(width * height * 4);
  let s = seed;
  for (let i = 0; i < width * height; i++) {
    for (let c = 0; c < 3; c++) {
      s = (s * 1103515245 + 12345) >>> 0;
      data[4 * i + c] = s >>> 24;
    }
    data[4 * i + 3] = alpha(i);
  }
  return { width, height, data };
}

function flat(width: number, height: number, rgba: [number, number, number, number]): Picture {
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) data.set(rgba, 4 * i);
  return { width, height, data };
}

const blank = (width: number, height: number) => ({ width, height, data: new Uint8ClampedArray(width * height * 4) });

describe('renderMesh', () => {
  it('identity deformation reproduces the texture exactly inside the mesh (opaque and translucent texels)', () => {
    const polygon = resample(stickFigure, 7);
    const mesh = meshFromPolygon(polygon);
    const texture = noise(200, 250, (i) => 1 + ((i * 37) % 255));
    const out = blank(200, 250);
    renderMesh(texture, mesh.vertices, mesh.vertices, mesh.triangles, out);
    let covered = 0;
    const wrong: string[] = [];
    const strictlyInside = (x: number, y: number) => [[1, 1], [-1, -1], [1, -1], [-1, 1]].every(([dx, dy]) => insidePolygon(polygon, x + dx * 0.01, y + dy * 0.01));
    for (let y = 0; y < 250; y++) {
      for (let x = 0; x < 200; x++) {
        const i = 4 * (y * 200 + x);
        if (out.data[i + 3] === 0) {
          if (strictlyInside(x, y)) wrong.push(`(${x}, ${y}) inside but not drawn`);
          continue;
        }
        covered++;
        for (let c = 0; c < 4; c++) if (out.data[i + c] !== texture.data[i + c]) wrong.push(`(${x}, ${y}) channel ${c}`);
      }
    }
    expect(wrong).toEqual([]);
    expect(covered).toBeGreaterThan(5000);
  });

  it('a square split into 2 triangles covers every inside pixel exactly once (top-left rule)', () => {
    const texture = flat(16, 16, [200, 100, 50, 100]);
    for (const [x0, y0, x1, y1] of [[2, 3, 10, 9], [2.5, 3.25, 10.5, 9.75], [1.3, 0.7, 12.9, 14.1]]) {
      for (const diagonal of [0, 1]) {
        const vertices = new Float64Array([x0, y0, x1, y0, x1, y1, x0, y1]);
        const triangles = diagonal ? new Uint32Array([0, 1, 2, 0, 2, 3]) : new Uint32Array([0, 1, 3, 1, 2, 3]);
        const out = blank(16, 16);
        renderMesh(texture, vertices, vertices, triangles, out);
        const alphas: number[] = [];
        const expected: number[] = [];
        for (let y = 0; y < 16; y++) {
          for (let x = 0; x < 16; x++) {
            // Half-open: the top and left edges are in, the bottom and right edges out.
            expected.push(x >= x0 && x < x1 && y >= y0 && y < y1 ? 100 : 0);
            alphas.push(out.data[4 * (y * 16 + x) + 3]);
          }
        }
        expect(alphas).toEqual(expected);
      }
    }
  });

  it('property: any triangulation, rigidly moved, covers the pixels inside its hull exactly once', () => {
    const texture = flat(64, 64, [10, 20, 30, 100]);
    fc.assert(
      fc.property(
        // On the 1/64 px grid, as every mesh the pipeline makes (simplifyContour's step 5): points 1e-14 px apart
        // (seed 1805555537) snap together and their sliver triangles cover a pixel twice.
        fc.array(fc.tuple(fc.integer({ min: 4 * 64, max: 60 * 64 }), fc.integer({ min: 4 * 64, max: 60 * 64 })).map(([x, y]) => [x / 64, y / 64] as [number, number]), { minLength: 3, maxLength: 40 }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        (points, angle) => {
          const d = new Delaunator(new Float64Array(points.flat()));
          if (d.triangles.length === 0) return;
          const [cx, cy] = [32, 32];
          const deformed = new Float64Array(points.flatMap(([x, y]) => [
            cx + Math.cos(angle) * (x - cx) - Math.sin(angle) * (y - cy),
            cy + Math.sin(angle) * (x - cx) + Math.cos(angle) * (y - cy),
          ]));
          const out = blank(64, 64);
          renderMesh(texture, new Float64Array(points.flat()), deformed, d.triangles, out);
          const hull = [...d.hull].map((v) => [deformed[2 * v], deformed[2 * v + 1]] as [number, number]);
          const wrong: string[] = [];
          for (let y = 0; y < 64; y++) {
            for (let x = 0; x < 64; x++) {
              const a = out.data[4 * (y * 64 + x) + 3];
              if (a !== 0 && a !== 100) wrong.push(`(${x}, ${y}) blended twice`);
              // Positions snap to 1/256 px: pixel centres closer than that to the hull may go either way.
              else if (a === 0 && insidePolygon(hull, x, y) && distanceToPolygon(hull, x, y) > 0.005) wrong.push(`(${x}, ${y}) missed`);
            }
          }
          expect(wrong).toEqual([]);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('a 180° rotation of a full-picture mesh flips the picture', () => {
    const [w, h] = [37, 23];
    const texture = noise(w, h, () => 255, 7);
    const rest = new Float64Array([-0.5, -0.5, w - 0.5, -0.5, w - 0.5, h - 0.5, -0.5, h - 0.5]);
    const [cx, cy] = [(w - 1) / 2, (h - 1) / 2];
    const deformed = rest.map((v, k) => (k % 2 === 0 ? 2 * cx - v : 2 * cy - v));
    const out = blank(w, h);
    renderMesh(texture, rest, deformed, new Uint32Array([0, 1, 2, 0, 2, 3]), out);
    const flipped = new Uint8ClampedArray(w * h * 4);
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        const j = 4 * ((h - 1 - y) * w + (w - 1 - x));
        flipped.set(texture.data.subarray(j, j + 4), 4 * (y * w + x));
      }
    }
    expect(out.data).toEqual(flipped);
  });

  it('composites straight alpha source-over onto what is there, and interpolates bilinearly in between', () => {
    const texture = flat(4, 4, [255, 0, 0, 64]);
    const target = { width: 4, height: 4, data: new Uint8Array(flat(4, 4, [0, 0, 255, 255]).data) };
    const quad = new Float64Array([-0.5, -0.5, 3.5, -0.5, 3.5, 3.5, -0.5, 3.5]);
    renderMesh(texture, quad, quad, new Uint32Array([0, 1, 2, 0, 2, 3]), target);
    const s = 64 / 255;
    expect([...target.data.subarray(0, 4)]).toEqual([Math.round(255 * s), 0, Math.round(255 * (1 - s)), 255]);
    // A 2-pixel texture black | white, stretched: the pixel half-way gets the mean.
    const ramp = { width: 2, height: 1, data: new Uint8Array([0, 0, 0, 255, 255, 255, 255, 255]) };
    const out = blank(5, 1);
    renderMesh(ramp, new Float64Array([0, -1, 1, -1, 1, 1, 0, 1]), new Float64Array([0, -1, 4.5, -1, 4.5, 1, 0, 1]), new Uint32Array([0, 1, 2, 0, 2, 3]), out);
    expect([0, 1, 2, 3, 4].map((x) => out.data[4 * x])).toEqual([0, 57, 113, 170, 227]);
  });

  it('dropTurnedOver skips a fold\'s flap (a triangle whose winding the deformation reverses), and only that', () => {
    const texture = noise(16, 16, () => 255);
    const rest = new Float64Array([0, 0, 10, 0, 10, 10, 0, 10]);
    // Corner 3 pulled across the diagonal 0–2: triangle (0, 2, 3) turns over onto (0, 1, 2).
    const folded = new Float64Array([0, 0, 10, 0, 10, 10, 8, 2]);
    const flapFirst = new Uint32Array([0, 2, 3, 0, 1, 2]);
    const render = (triangles: Uint32Array, dropTurnedOver: boolean) => {
      const out = blank(16, 16);
      renderMesh(texture, rest, folded, triangles, out, new Uint8Array(256), { dropTurnedOver });
      return Array.from(out.data);
    };
    const keptOnly = render(new Uint32Array([0, 1, 2]), false);
    expect(render(flapFirst, true)).toEqual(keptOnly);
    // Without the option the flap, drawn first, wins the pixels it covers.
    expect(render(flapFirst, false)).not.toEqual(keptOnly);
    // A mirror turns every triangle over, yet the rest winding is the reference, not the screen's.
    const mirrored = new Float64Array([10, 0, 0, 0, 0, 10, 10, 10]);
    const out = blank(16, 16);
    renderMesh(texture, rest, mirrored, new Uint32Array([0, 1, 2, 0, 2, 3]), out, undefined, { dropTurnedOver: true });
    expect(out.data.some((v) => v !== 0)).toBe(false);
    renderMesh(texture, rest, rest, new Uint32Array([0, 2, 1, 0, 3, 2]), out, undefined, { dropTurnedOver: true });
    expect(out.data.filter((_, i) => i % 4 === 3 && out.data[i] === 255).length).toBeGreaterThan(90);
  });

  it('rejects mismatched arrays', () => {
    const t = flat(2, 2, [0, 0, 0, 255]);
    expect(() => renderMesh(t, new Float64Array(4), new Float64Array(6), new Uint32Array(0), blank(2, 2))).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    expect(() => renderMesh(t, new Float64Array(4), new Float64Array(4), new Uint32Array([0, 1, 2]), blank(2, 2))).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    expect(() => renderMesh(t, new Float64Array(0), new Float64Array(0), new Uint32Array(0), { width: 3, height: 3, data: new Uint8Array(4) })).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
  });
});

function distanceToPolygon(polygon: [number, number][], x: number, y: number): number {
  let best = Infinity;
  for (let i = 0; i < polygon.length; i++) {
    const [ax, ay] = polygon[i];
    const [bx, by] = polygon[(i + 1) % polygon.length];
    const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
    const s = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / l2)) : 0;
    best = Math.min(best, Math.hypot(ax + s * (bx - ax) - x, ay + s * (by - ay) - y));
  }
  return best;
}
