// Steps the end-to-end files take on the editor page through its test bridge (`window.__hone`): image points to
// the page, frames, hovering, drags and Pose-tool turns, opening a picture. Points are image pixels.
import type { Page } from 'playwright-core';
import { waitReady } from './harness.ts';

export type P = { x: number; y: number };
/** The bridge's skeleton: posed joints (image pixels; kind 0 = end) and bones as joint pairs. */
export type SkeletonView = { joints: { x: number; y: number; kind: number }[]; bones: number[] };
type Bridge = {
  picture: { name: string } | null;
  skeleton(): SkeletonView | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { pivotJoint: number } | null;
  setLayer(name: string, on: boolean): void;
};
declare const window: Window & { __hone: Bridge };

/** The steps, bound to the page `page()` returns when they run (the page is made in `beforeAll`). */
export function pageSteps(page: () => Page) {
  const toClient = (p: P) => page().evaluate((q) => window.__hone.toClient(q.x, q.y), p);
  /** Two animation frames: the editor has drawn what was done before. */
  const frame = () => page().evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const skeleton = async () => (await page().evaluate(() => window.__hone.skeleton()))!;
  /** Shows only the named overlay layers (contour, triangles, axis, skeleton). */
  const layers = (on: string[]) => page().evaluate((l) => ['contour', 'triangles', 'axis', 'skeleton'].forEach((n) => window.__hone.setLayer(n, l.includes(n))), on);

  async function hover(p: P): Promise<void> {
    const q = await toClient(p);
    await page().mouse.move(q.x, q.y);
    await frame();
  }

  /** Presses at `from`, moves in `steps` to `to`, releases. */
  async function dragTo(from: P, to: P, steps = 14): Promise<void> {
    const a = await toClient(from);
    const b = await toClient(to);
    await page().mouse.move(a.x, a.y);
    await page().mouse.down();
    for (let k = 1; k <= steps; k++) await page().mouse.move(a.x + ((b.x - a.x) * k) / steps, a.y + ((b.y - a.y) * k) / steps);
    await page().mouse.up();
  }

  /** Drags the part at `at` round its pivot by about `degrees` (clockwise on screen) in `steps`, with the Pose tool. */
  async function turn(at: P, degrees: number, steps = 12): Promise<void> {
    const part = (await page().evaluate((p) => window.__hone.pick(p.x, p.y), at))!;
    const c = (await skeleton()).joints[part.pivotJoint];
    const r = Math.hypot(at.x - c.x, at.y - c.y);
    const a0 = Math.atan2(at.y - c.y, at.x - c.x);
    await hover(at);
    await page().mouse.down();
    for (let k = 1; k <= steps; k++) {
      const a = a0 + ((degrees * Math.PI) / 180) * (k / steps);
      const q = await toClient({ x: c.x + r * Math.cos(a), y: c.y + r * Math.sin(a) });
      await page().mouse.move(q.x, q.y);
    }
    await page().mouse.up();
    await frame();
  }

  /** Opens a PNG through the page's file input and waits for its rig. */
  async function openPng(name: string, buffer: Buffer): Promise<void> {
    await page().setInputFiles('#file', { name, mimeType: 'image/png', buffer });
    await page().waitForFunction((n) => window.__hone.picture?.name === n, name);
    await waitReady(page());
  }

  return { toClient, frame, skeleton, layers, hover, dragTo, turn, openPng };
}
