// Generated line drawings for the cut tests: black lines on white paper, all in image pixels.
import type { Picture } from '../../src/types.ts';

/** The folded arm's centre line (shoulder → hand) and half width, in image pixels. */
export interface FoldedArm {
  readonly shoulder: readonly [number, number];
  readonly hand: readonly [number, number];
  readonly radius: number;
}

/** Geometry of the default drawing: torso ellipse, head circle, arm across the torso. */
export const torso = { cx: 110, cy: 150, a: 70, b: 90 } as const;
export const head = { cx: 110, cy: 40, r: 32 } as const;
export const defaultArm: FoldedArm = { shoulder: [52, 110], hand: [150, 170], radius: 13 };

/**
 * A body (a torso ellipse and a head circle, one outline) with an arm folded across the torso, drawn as black
 * lines `lineWidth` px wide on white paper with faint paper noise: the arm's outline lies inside the body's,
 * open at the shoulder (where it merges with the body's outline) and round at the hand.
 * Optional `extras` draw more inner details (eyes, buttons) as small rings: [x, y, radius] each.
 */
export function foldedArmDrawing(options: { arm?: FoldedArm; lineWidth?: number; extras?: readonly (readonly [number, number, number])[]; armLine?: boolean } = {}): Picture {
  const width = 220;
  const height = 260;
  const arm = options.arm ?? defaultArm;
  const half = (options.lineWidth ?? 3) / 2;
  const data = new Uint8Array(width * height * 4);
  let seed = 12345;
  const noise = () => ((seed = (seed * 1103515245 + 12345) >>> 0) % 7) - 3;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const o = 4 * (y * width + x);
      const body = Math.min(ellipseDistance(x, y), Math.hypot(x - head.cx, y - head.cy) - head.r);
      let ink = Math.abs(body) <= half;
      if (options.armLine !== false && body < 0) ink ||= armLine(x, y, arm, half);
      for (const [ex, ey, er] of options.extras ?? []) ink ||= Math.abs(Math.hypot(x - ex, y - ey) - er) <= half;
      const v = ink ? 20 : 240 + noise();
      data[o] = data[o + 1] = data[o + 2] = v;
      data[o + 3] = 255;
    }
  }
  return { width, height, data };
}

/** Approximate signed distance to the torso ellipse (negative inside). */
function ellipseDistance(x: number, y: number): number {
  const q = Math.hypot((x - torso.cx) / torso.a, (y - torso.cy) / torso.b);
  return (q - 1) * Math.min(torso.a, torso.b);
}

/** On the arm's outline: the capsule's boundary, except the half-disc cap at the shoulder (merged into the body). */
function armLine(x: number, y: number, arm: FoldedArm, half: number): boolean {
  const [sx, sy] = arm.shoulder;
  const [hx, hy] = arm.hand;
  const ex = hx - sx;
  const ey = hy - sy;
  const s = ((x - sx) * ex + (y - sy) * ey) / (ex * ex + ey * ey);
  if (s < 0) return false;
  const t = Math.min(1, s);
  const d = Math.hypot(x - sx - t * ex, y - sy - t * ey);
  return Math.abs(d - arm.radius) <= half;
}

/** True when (x, y) lies inside the arm's capsule grown by `margin` px. */
export function insideArm(x: number, y: number, arm: FoldedArm = defaultArm, margin = 0): boolean {
  const [sx, sy] = arm.shoulder;
  const [hx, hy] = arm.hand;
  const ex = hx - sx;
  const ey = hy - sy;
  const t = Math.max(0, Math.min(1, ((x - sx) * ex + (y - sy) * ey) / (ex * ex + ey * ey)));
  return Math.hypot(x - sx - t * ex, y - sy - t * ey) <= arm.radius + margin;
}

/** A cut stroke along the drawn arm's outline: from outside the body under the shoulder, along the lower edge, round the hand, back along the upper edge. */
export function armStroke(): Float64Array {
  const [sx, sy] = defaultArm.shoulder;
  const [hx, hy] = defaultArm.hand;
  const r = defaultArm.radius;
  const length = Math.hypot(hx - sx, hy - sy);
  const ux = (hx - sx) / length;
  const uy = (hy - sy) / length;
  // n: the arm's lower side (y down: the left normal of shoulder → hand, pointing down-left here).
  const nx = -uy;
  const ny = ux;
  const out: number[] = [sx - 20 * ux + r * nx, sy - 20 * uy + r * ny];
  for (let a = 0; a <= 180; a += 15) {
    const t = (a * Math.PI) / 180;
    out.push(hx + r * (Math.cos(t) * nx + Math.sin(t) * ux), hy + r * (Math.cos(t) * ny + Math.sin(t) * uy));
  }
  out.push(sx + 4 * ux - r * nx, sy + 4 * uy - r * ny);
  return Float64Array.from(out);
}
