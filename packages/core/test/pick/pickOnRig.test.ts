// End to end: the whole pipeline (buildRig) on a generated stick-figure picture, then the paper's pick.
import { describe, it, expect } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { rotatePart } from '../../src/deform/rotatePart.ts';
import { renderMesh } from '../../src/render/renderMesh.ts';
import { JointKind, type Picture } from '../../src/types.ts';
import { centroid } from './meshHelpers.ts';

type Capsule = { ax: number; ay: number; bx: number; by: number; r: number };
const shoulder = { x: 200, y: 150 };
const hip = { x: 200, y: 250 };
const limbs: Record<string, Capsule> = {
  leftArm: { ax: shoulder.x, ay: shoulder.y, bx: 95, by: 215, r: 10 },
  rightArm: { ax: shoulder.x, ay: shoulder.y, bx: 305, by: 215, r: 10 },
  leftLeg: { ax: hip.x, ay: hip.y, bx: 145, by: 365, r: 12 },
  rightLeg: { ax: hip.x, ay: hip.y, bx: 255, by: 365, r: 12 },
  head: { ax: 200, ay: 85, bx: 200, by: 85, r: 32 },
};
const body: Capsule = { ax: 200, ay: 120, bx: 200, by: 250, r: 20 };

function capsuleDistance(c: Capsule, x: number, y: number): number {
  const ex = c.bx - c.ax, ey = c.by - c.ay;
  const l2 = ex * ex + ey * ey;
  const s = l2 > 0 ? Math.max(0, Math.min(1, ((x - c.ax) * ex + (y - c.ay) * ey) / l2)) : 0;
  return Math.hypot(c.ax + s * ex - x, c.ay + s * ey - y) - c.r;
}

/** 400×400, black figure on white paper, opaque. */
function stickPicture(): Picture {
  const [w, h] = [400, 400];
  const data = new Uint8Array(w * h * 4).fill(255);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const d = Math.min(capsuleDistance(body, x, y), ...Object.values(limbs).map((c) => capsuleDistance(c, x, y)));
      const ink = Math.max(0, Math.min(1, 0.5 - d)); // one pixel of anti-aliasing
      const v = Math.round(255 * (1 - ink));
      data.set([v, v, v], 4 * (y * w + x));
    }
  }
  return { width: w, height: h, data };
}

/** Distance along a limb from its root, for a point within its capsule (else -1). */
function alongLimb(c: Capsule, x: number, y: number): number {
  if (capsuleDistance(c, x, y) > 0) return -1;
  return Math.hypot(x - c.ax, y - c.ay);
}

describe('pick on the pipeline run on a generated stick figure', () => {
  const picture = stickPicture();
  const rig = buildRig(picture);
  const { skeleton, mesh } = rig;

  it.each([
    ['leftArm', 102, 208],
    ['rightArm', 298, 208],
  ] as const)('a click near the hand of %s selects that arm, pivots at the shoulder branch point, moves the arm only', (name, px, py) => {
    const part = pickPart(skeleton, mesh, px, py);
    expect(part.fallback).toBe(false);
    const limb = limbs[name];
    const joint = (j: number) => [skeleton.joints[2 * j], skeleton.joints[2 * j + 1]] as const;
    const [tx, ty] = joint(part.tipJoint);
    const [sx, sy] = joint(part.pivotJoint);
    expect(skeleton.jointKinds[part.tipJoint]).toBe(JointKind.end);
    expect(Math.hypot(tx - limb.bx, ty - limb.by)).toBeLessThan(20);
    expect(skeleton.jointKinds[part.pivotJoint]).toBe(JointKind.branch);
    expect(Math.hypot(sx - shoulder.x, sy - shoulder.y)).toBeLessThan(35);
    const region = new Set(part.triangles);
    const missing: number[] = [];
    const foreign: string[] = [];
    for (let t = 0; t < mesh.triangles.length / 3; t++) {
      const [cx, cy] = centroid(mesh, t);
      // The arm's triangles: inside its capsule, clear of the body (more than 40 px from the shoulder).
      if (alongLimb(limb, cx, cy) > 40 && !region.has(t)) missing.push(t);
      for (const [other, c] of Object.entries(limbs)) {
        if (other === name || !region.has(t)) continue;
        const d = other === 'head' ? (capsuleDistance(c, cx, cy) <= 0 ? 1e9 : -1) : alongLimb(c, cx, cy);
        if (d > 30) foreign.push(`${t} in ${other}`);
      }
    }
    expect(missing).toEqual([]);
    expect(foreign).toEqual([]);
    expect(region.size).toBeGreaterThan(5);
  });

  it('rotating the picked arm and drawing it leaves the rest of the picture in place', () => {
    const part = pickPart(skeleton, mesh, 102, 208);
    const px = skeleton.joints[2 * part.pivotJoint], py = skeleton.joints[2 * part.pivotJoint + 1];
    const deformed = rotatePart(mesh.vertices, mesh.triangles, part.triangles, px, py, Math.PI / 3);
    const out = { width: 400, height: 400, data: new Uint8ClampedArray(400 * 400 * 4) };
    renderMesh(picture, mesh.vertices, deformed, mesh.triangles, out);
    // The right leg's foot area is drawn exactly as in the picture; the old left hand is no longer drawn.
    for (let y = 340; y < 360; y++) for (let x = 245; x < 262; x++) if (out.data[4 * (y * 400 + x) + 3]) expect(out.data[4 * (y * 400 + x)]).toBe(picture.data[4 * (y * 400 + x)]);
    expect(out.data[4 * (212 * 400 + 98) + 3]).toBe(0);
  });
});
