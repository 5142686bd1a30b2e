// Skeleton editing in the editor, in Debian's Chromium: move a joint by dragging it, add and remove joints,
// undo, and a change of detail that keeps the moved joint where it was put.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { editorSession, screenshotsDir } from './harness.ts';
import { boxDifference, shoot } from './pixels.ts';
import { pageSteps, type P } from './pageSteps.ts';

type Hone = {
  ready: boolean; busy: boolean; state: string; tool: string; notice: string; undoCount: number; detail: number;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number } | null;
  setDetail(v: number): void;
};
declare const window: Window & { __hone: Hone };

let page: Page;
const errors: string[] = [];
const session = editorSession(errors);
const hone = <T>(fn: (h: Hone) => T) => page.evaluate(`(${fn.toString()})(window.__hone)`) as Promise<T>;
const skeleton = () => hone((h) => h.skeleton()!);
const { toClient: client, frame, dragTo } = pageSteps(() => page);
const nearest = (joints: P[], p: P) => joints.reduce((b, j, i) => (Math.hypot(j.x - p.x, j.y - p.y) < Math.hypot(joints[b].x - p.x, joints[b].y - p.y) ? i : b), 0);
const other = (bones: number[], j: number) => {
  const k = bones.indexOf(j);
  return bones[k % 2 === 0 ? k + 1 : k - 1];
};
const waitIdle = () => page.waitForFunction(() => window.__hone.ready && !window.__hone.busy, undefined, { timeout: 60_000 });

async function drag(from: P, to: P, steps = 10) {
  await dragTo(from, to, steps);
  await frame();
}

beforeAll(async () => {
  page = await session.start();
});
afterAll(() => session.stop());

describe('skeleton editing', () => {
  let hand = -1;
  let target: P = { x: 0, y: 0 };

  it('B selects the Skeleton tool', async () => {
    await page.keyboard.press('b');
    expect(await hone((h) => [h.tool, h.state])).toEqual(['skeleton', 'skeleton.idle']);
    expect(await page.getAttribute('#tool-skeleton', 'aria-pressed')).toBe('true');
  });

  it('dragging a hand joint moves it and its bone follows (overlay and pick)', async () => {
    const sk = await skeleton();
    const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0);
    hand = ends.reduce((a, b) => (b.x > a.x ? b : a)).i;
    const h = sk.joints[hand];
    const n = sk.joints[other(sk.bones, hand)];
    // A place inside the character, off the bone's line: 30% along the bone and sideways.
    const base = { x: h.x + 0.3 * (n.x - h.x), y: h.y + 0.3 * (n.y - h.y) };
    const length = Math.hypot(n.x - h.x, n.y - h.y);
    const side = { x: -(n.y - h.y) / length, y: (n.x - h.x) / length };
    for (const f of [0.25, -0.25, 0.18, -0.18, 0.12, -0.12, 0.06, -0.06]) {
      const p = { x: base.x + f * length * side.x, y: base.y + f * length * side.y };
      if (await hone(new Function('h', `return h.pick(${p.x}, ${p.y})`) as (h: Hone) => unknown)) {
        target = p;
        break;
      }
    }
    expect(target.x).not.toBe(0);
    const before = await shoot(page);
    const undo0 = await hone((x) => x.undoCount);
    await drag(h, target);
    expect(await hone((x) => x.notice)).toBe('joint moved');
    expect(await hone((x) => x.undoCount)).toBe(undo0 + 1);
    const after = await skeleton();
    // The joint is where the pointer let go (to the pixel: client coordinates are whole CSS pixels).
    expect(Math.hypot(after.joints[hand].x - target.x, after.joints[hand].y - target.y)).toBeLessThan(1.5);
    expect(after.bones).toEqual(sk.bones);
    // The bone follows: the overlay changed along the new bone and where the old one was.
    const shot = await shoot(page);
    const mid = (a: P, b: P) => ({ x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });
    const newMid = await client(mid(n, after.joints[hand]));
    const oldMid = await client(mid(n, h));
    expect(boxDifference(before, shot, newMid.x, newMid.y, 3)).toBeGreaterThan(8);
    expect(boxDifference(before, shot, oldMid.x, oldMid.y, 3)).toBeGreaterThan(8);
    // A pick near the moved end turns that bone, its tip at the moved joint.
    const q = { x: 0.8 * after.joints[hand].x + 0.2 * n.x, y: 0.8 * after.joints[hand].y + 0.2 * n.y };
    const part = await hone(new Function('h', `return h.pick(${q.x}, ${q.y})`) as (h: Hone) => { tipJoint: number } | null);
    expect(part?.tipJoint).toBe(hand);
  });

  it('a double click on a bone adds a joint; a right click removes it; Delete removes an end joint; undo', async () => {
    const sk = await skeleton();
    const count = sk.joints.length;
    const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0 && j.i !== hand);
    const left = ends.reduce((a, b) => (b.x < a.x ? b : a)).i;
    const l = sk.joints[left];
    const m = sk.joints[other(sk.bones, left)];
    const at = await client({ x: (l.x + m.x) / 2, y: (l.y + m.y) / 2 });
    await page.mouse.dblclick(at.x, at.y);
    await frame();
    expect(await hone((h) => h.notice)).toBe('joint added');
    const added = await skeleton();
    expect(added.joints).toHaveLength(count + 1);
    expect(added.joints[count].kind).toBe(2);
    const p = await client(added.joints[count]);
    await page.mouse.click(p.x, p.y, { button: 'right' });
    await frame();
    expect(await hone((h) => h.notice)).toBe('joint removed');
    expect((await skeleton()).joints).toHaveLength(count);
    // Select the left hand with a click, Delete drops its twig.
    const c = await client(l);
    await page.mouse.click(c.x, c.y);
    await page.keyboard.press('Delete');
    await frame();
    expect(await hone((h) => h.notice)).toBe('joint removed');
    const removed = await skeleton();
    expect(removed.joints).toHaveLength(count - 1);
    expect(removed.bones).toHaveLength(sk.bones.length - 2);
    await page.keyboard.press('Control+z');
    await frame();
    const back = await skeleton();
    expect(back.joints).toHaveLength(count);
    expect(back.joints[left]).toEqual(sk.joints[left]);
  });

  it('another detail keeps the moved joint where it was put; the page says how many edits applied', async () => {
    await hone((h) => h.setDetail(0.8));
    await page.waitForFunction(() => window.__hone.detail === 0.8, undefined, { timeout: 60_000 });
    await waitIdle();
    await frame();
    const sk = await skeleton();
    const moved = nearest(sk.joints, target);
    expect(Math.hypot(sk.joints[moved].x - target.x, sk.joints[moved].y - target.y)).toBeLessThan(1.5);
    expect(await hone((h) => h.notice)).toMatch(/skeleton edit\(s\) applied/);
    const line = await page.textContent('#skeleton-edits');
    expect(line).toMatch(/^Skeleton: 3 edit\(s\), \d applied/);
    // For the screenshot: the moved joint held again and pulled a little further (its bones follow, dashed).
    const m = await client(sk.joints[moved]);
    await page.mouse.move(m.x, m.y);
    await page.mouse.down();
    await page.mouse.move(m.x - 12, m.y - 16, { steps: 4 });
    await frame();
    expect(await hone((h) => h.state)).toBe('skeleton.dragging');
    writeFileSync(resolve(screenshotsDir, 'skeleton-edit.png'), (await shoot(page)).png);
    await page.keyboard.press('Escape');
    await page.mouse.up();
    // Escape abandoned the drag: the joint stays where the edit put it.
    const still = await skeleton();
    expect(still.joints[moved]).toEqual(sk.joints[moved]);
    expect(errors).toEqual([]);
  });

  it('the Holes box (on by default) re-runs the pipeline when switched off', async () => {
    expect(await page.isChecked('#holes')).toBe(true);
    const undo = await hone((h) => h.undoCount);
    await page.click('#holes');
    await page.waitForFunction((u) => window.__hone.undoCount > u, undo, { timeout: 60_000 });
    await waitIdle();
    expect(await page.isChecked('#holes')).toBe(false);
    expect(errors).toEqual([]);
  });
});
