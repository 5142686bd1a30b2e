// The editor's fill behind the character (worker/fillBehind.ts) under a cut part is the body's colour, as core's
// posePicture makes it for the CLI, not the paper's: a folded arm over a coloured body, turned out, uncovers body.
import { describe, expect, it } from 'vitest';
import { fillBehindPixels, hiddenPartsOf } from '../src/worker/fillBehind.ts';
import { buildRig } from '../../core/src/pipeline/buildRig.ts';
import { pickCutPart } from '../../core/src/cuts/pickCutPart.ts';
import { cutPartDepth } from '../../core/src/cuts/cutPartDepth.ts';
import { rotatePart } from '../../core/src/deform/rotatePart.ts';
import { posePicture } from '../../core/src/render/posePicture.ts';
import { insideRing } from '../../core/src/cuts/insideRing.ts';
import { dilateMask } from '../../core/src/render/dilateMask.ts';
import { armStroke, defaultArm, foldedArmDrawing } from '../../core/test/cuts/foldedArmDrawing.ts';
import type { Picture } from '../../core/src/types.ts';

const SKIN = [225, 160, 100] as const;

/** The folded-arm line drawing with the body (every light pixel the paper outside cannot reach) painted skin colour. */
function colouredDrawing(): Picture {
  const p = foldedArmDrawing();
  const { width, height, data } = p;
  const outside = new Uint8Array(width * height);
  const stack: number[] = [0];
  outside[0] = 1;
  while (stack.length > 0) {
    const i = stack.pop()!;
    const x = i % width, y = (i - x) / width;
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const nx = x + dx, ny = y + dy;
      const n = ny * width + nx;
      if (nx < 0 || ny < 0 || nx >= width || ny >= height || outside[n] || data[4 * n] < 128) continue;
      outside[n] = 1;
      stack.push(n);
    }
  }
  const out = new Uint8Array(data);
  for (let i = 0; i < width * height; i++) if (!outside[i] && data[4 * i] >= 128) out.set(SKIN, 4 * i);
  return { width, height, data: out };
}

const picture = colouredDrawing();
const rig = buildRig(picture, { cuts: [armStroke()] });
const { width, height } = picture;

/** The masks fillBehind draws on its canvas, made here in plain code: body, hole (body + ink line), hidden arm. */
function masks() {
  const body = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) body[y * width + x] = insideRing(rig.polygon.points, x, y) ? 1 : 0;
  const hole = dilateMask(body, width, height, 3);
  const parts = hiddenPartsOf(rig)!;
  const hidden = new Uint8Array(width * height);
  const { vertices: v, triangles: tr } = parts.mesh;
  for (let t = 0; t < parts.flags.length; t++) {
    if (!parts.flags[t]) continue;
    const [a, b, c] = [tr[3 * t], tr[3 * t + 1], tr[3 * t + 2]];
    const ring = Float64Array.of(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], v[2 * c], v[2 * c + 1]);
    const x0 = Math.floor(Math.min(ring[0], ring[2], ring[4])), x1 = Math.ceil(Math.max(ring[0], ring[2], ring[4]));
    const y0 = Math.floor(Math.min(ring[1], ring[3], ring[5])), y1 = Math.ceil(Math.max(ring[1], ring[3], ring[5]));
    for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) if (insideRing(ring, x, y)) hidden[y * width + x] = 1;
  }
  return { body, hole, hidden: dilateMask(hidden, width, height, 1) };
}

/** Points on the forearm's rest centre line, away from the shoulder (image pixels). */
const along = [0.55, 0.75, 0.9].map((s) => [Math.round(defaultArm.shoulder[0] + s * 98), Math.round(defaultArm.shoulder[1] + s * 60)] as const);
const at = (rgba: ArrayLike<number>, [x, y]: readonly [number, number]) => [rgba[4 * (y * width + x)], rgba[4 * (y * width + x) + 1], rgba[4 * (y * width + x) + 2], rgba[4 * (y * width + x) + 3]];
const far = (a: readonly number[], b: readonly number[]) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));

describe('the editor fills behind a cut part from the body, as the CLI does', () => {
  it('the cut outlines the arm: hidden triangles exist', () => {
    expect(rig.cuts.length).toBeGreaterThan(0);
    const parts = hiddenPartsOf(rig)!;
    expect(parts.flags.some((f) => f > 0)).toBe(true);
    expect(hiddenPartsOf({ mesh: rig.mesh, cuts: [] })).toBeUndefined();
  });

  it('under the folded arm the fill is body colour (skin), not paper; without the cut parts it was paper', () => {
    const { body, hole, hidden } = masks();
    const filled = fillBehindPixels(picture, hole, body, hidden);
    const paper = fillBehindPixels(picture, hole, body, null);
    for (const p of along) {
      expect(at(filled, p)[3]).toBe(255);
      expect(far(at(filled, p), SKIN)).toBeLessThan(25);
      expect(Math.min(...at(paper, p).slice(0, 3))).toBeGreaterThan(200);
    }
    // Outside the hidden part nothing changed: the paper fill stays where no cut part lies.
    let changed = 0;
    for (let i = 0; i < hidden.length; i++) if (!hidden[i] && filled[4 * i] !== paper[4 * i]) changed++;
    expect(changed).toBe(0);
  });

  it('agrees with core posePicture (the CLI) at the uncovered place, the arm turned out', () => {
    const part = pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts, 125, 155);
    const px = rig.skeleton.joints[2 * part.pivotJoint], py = rig.skeleton.joints[2 * part.pivotJoint + 1];
    const deformed = rotatePart(rig.mesh.vertices, rig.mesh.triangles, part.triangles, px, py, 1.6);
    const posed = posePicture(picture, rig.mask!, rig.mesh.vertices, deformed, rig.mesh.triangles, cutPartDepth(rig.mesh, rig.cuts, part.triangles));
    const { body, hole, hidden } = masks();
    const filled = fillBehindPixels(picture, hole, body, hidden);
    for (const p of along) {
      expect(far(at(posed.data, p), SKIN)).toBeLessThan(25);
      expect(far(at(filled, p), at(posed.data, p))).toBeLessThan(20);
    }
  });
});
