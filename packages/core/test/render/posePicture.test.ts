import { describe, it, expect } from 'vitest';
import { posePicture } from '../../src/render/posePicture.ts';
import { rotatePart } from '../../src/deform/rotatePart.ts';
import type { Mask, Picture } from '../../src/types.ts';
import { centroid, insidePolygon, meshFromPolygon, resample, stickFigure } from '../pick/meshHelpers.ts';

const [W, H] = [200, 250];
const mesh = meshFromPolygon(resample(stickFigure, 5));
const armRegion = new Uint32Array(Array.from({ length: mesh.triangles.length / 3 }, (_, t) => t).filter((t) => centroid(mesh, t)[0] < 88 && Math.abs(centroid(mesh, t)[1] - 77) < 12));
const [pivotX, pivotY] = [90, 77];
const angle = -Math.PI / 4; // counter-clockwise on screen: the left arm swings down-left

/** The stick figure drawn blue with a red left arm (x < 90) on a white or transparent background. */
function figure(background: [number, number, number, number]): { picture: Picture; mask: Mask } {
  const data = new Uint8Array(W * H * 4);
  const mask = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const i = y * W + x;
      const inside = insidePolygon(stickFigure, x + 1e-3, y + 1e-3);
      mask[i] = inside ? 1 : 0;
      data.set(inside ? (x < 90 && y >= 70 && y <= 84 ? [255, 0, 0, 255] : [0, 0, 255, 255]) : background, 4 * i);
    }
  }
  return { picture: { width: W, height: H, data }, mask: { width: W, height: H, data: mask } };
}

const pixel = (p: Picture, x: number, y: number) => [...p.data.subarray(4 * (y * W + x), 4 * (y * W + x) + 4)];

describe.each([
  ['white paper', [255, 255, 255, 255]],
  ['transparent', [0, 0, 0, 0]],
] as const)('posePicture on a %s background', (_, background) => {
  const { picture, mask } = figure([...background]);

  it('the rest pose gives back the picture exactly', () => {
    const out = posePicture(picture, mask, mesh.vertices, mesh.vertices, mesh.triangles);
    expect(out.width).toBe(W);
    expect(out.height).toBe(H);
    expect(Buffer.from(out.data).equals(Buffer.from(picture.data))).toBe(true);
  });

  const deformed = rotatePart(mesh.vertices, mesh.triangles, armRegion, pivotX, pivotY, angle);
  const out = posePicture(picture, mask, mesh.vertices, deformed, mesh.triangles);

  it('pixels far from the moved arm are unchanged', () => {
    let changed = 0;
    let checked = 0;
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        if (!(x > 100 || y > 145 || y < 60)) continue;
        checked++;
        if (pixel(out, x, y).join() !== pixel(picture, x, y).join()) changed++;
      }
    }
    expect(checked).toBeGreaterThan(30000);
    expect(changed).toBe(0);
  });

  it("the arm's pixels appear at their rotated place, and its old place shows the background", () => {
    const [cos, sin] = [Math.cos(angle), Math.sin(angle)];
    let moved = 0;
    for (let y = 73; y <= 81; y++) {
      for (let x = 30; x <= 80; x++) {
        const rx = Math.round(pivotX + cos * (x - pivotX) - sin * (y - pivotY));
        const ry = Math.round(pivotY + sin * (x - pivotX) + cos * (y - pivotY));
        expect(pixel(out, rx, ry)).toEqual([255, 0, 0, 255]);
        moved++;
      }
    }
    expect(moved).toBe(9 * 51);
    for (let y = 72; y <= 82; y++) for (let x = 22; x <= 60; x++) expect(pixel(out, x, y)).toEqual([...background]);
  });

  it('draws only colours mixed from the picture\'s own (red, blue, background), opaque over paper', () => {
    // A foreign colour (green) would show a sampling or compositing error; a translucent pixel over paper a crack.
    const wrong: number[] = [];
    for (let i = 0; i < W * H; i++) {
      const [r, g, b, a] = out.data.subarray(4 * i, 4 * i + 4);
      if (background[3] === 255 && a !== 255) wrong.push(i);
      else if (a === 255 && !(g <= Math.min(r, b) + 1)) wrong.push(i); // a mix of red, blue and white has g ≤ r, b
    }
    expect(wrong).toEqual([]);
  });
});

describe('posePicture errors', () => {
  it('rejects a mask of another size and mismatched vertex arrays', () => {
    const { picture, mask } = figure([255, 255, 255, 255]);
    const small = { width: 10, height: 10, data: new Uint8Array(100) };
    expect(() => posePicture(picture, small, mesh.vertices, mesh.vertices, mesh.triangles)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    expect(() => posePicture(picture, mask, mesh.vertices, new Float64Array(4), mesh.triangles)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
  });
});
