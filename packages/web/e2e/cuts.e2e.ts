// Cuts in the editor, in Debian's Chromium: a drawing with an arm folded across the body; the arm is found from
// its inner lines (and, inner lines off, from one cut stroke), picked, and turned out in front of the body.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import sharp from 'sharp';
import { editorSession, screenshotsDir, waitReady } from './harness.ts';
import { boxDifference, pixel, shoot } from './pixels.ts';
import { armStroke, defaultArm, foldedArmDrawing } from '../../core/test/cuts/foldedArmDrawing.ts';
import { pageSteps, type P } from './pageSteps.ts';

type Hone = {
  state: string; tool: string;
  pose: { type: string; pivotJoint?: number; angleDeg?: number; regionSize?: number }[];
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number; triangles?: number[] } | null;
  setLayer(name: string, on: boolean): void;
};
declare const window: Window & { __hone: Hone };

/** The drawing is made at twice the test drawing's size, so the screenshots read well. */
const S = 2;
let page: Page;
const errors: string[] = [];
const session = editorSession(errors);
const { toClient, frame, skeleton, layers, turn, openPng } = pageSteps(() => page);
const hone = <K extends keyof Hone>(key: K) => page.evaluate((k) => JSON.parse(JSON.stringify(window.__hone[k as keyof Hone] ?? null)), key) as Promise<Hone[K]>;

/** On the forearm (image pixels of the doubled drawing), and points along the forearm's rest centre line. */
const forearm = { x: 125 * S, y: 155 * S };
const shoulder = { x: defaultArm.shoulder[0] * S, y: defaultArm.shoulder[1] * S };
const alongArm = (s: number): P => ({ x: (defaultArm.shoulder[0] + s * 98) * S, y: (defaultArm.shoulder[1] + s * 60) * S });

async function openDrawing(): Promise<void> {
  const small = foldedArmDrawing();
  const buffer = await sharp(Buffer.from(small.data), { raw: { width: small.width, height: small.height, channels: 4 } })
    .resize(small.width * S, small.height * S, { kernel: 'cubic' }).png().toBuffer();
  await openPng('folded-arm.png', buffer);
}

/** The picked part at the forearm must be the arm: pivot near the shoulder, tip near the hand. */
async function expectArmPicked(): Promise<void> {
  const part = (await page.evaluate((p) => window.__hone.pick(p.x, p.y), forearm))!;
  expect(part).not.toBeNull();
  const joints = (await skeleton()).joints;
  const pivot = joints[part.pivotJoint];
  const tip = joints[part.tipJoint];
  expect(Math.hypot(pivot.x - shoulder.x, pivot.y - shoulder.y)).toBeLessThan(30 * S);
  expect(Math.hypot(tip.x - defaultArm.hand[0] * S, tip.y - defaultArm.hand[1] * S)).toBeLessThan(defaultArm.radius * S);
}

beforeAll(async () => {
  page = await session.start();
}, 90_000);
afterAll(() => session.stop());

describe('cuts in the editor', () => {
  it('inner lines: the folded arm is a part of its own, picked on the forearm and turned out in front of the body', async () => {
    await openDrawing();
    await expectArmPicked();
    // Before: the arm's region highlighted under the pointer, skeleton shown.
    await layers(['skeleton']);
    const at = await toClient(forearm);
    await page.mouse.move(at.x, at.y);
    await frame();
    expect(await hone('state')).toBe('pose.hovering');
    const before = await shoot(page);
    writeFileSync(resolve(screenshotsDir, 'cut-before.png'), before.png);
    // Turn the arm out, about the shoulder, by 95° clockwise (down and out of the body).
    await turn(forearm, 95, 16);
    const pose = await hone('pose');
    expect(pose).toHaveLength(1);
    expect(pose[0].type).toBe('rotate');
    await page.mouse.move(5, 845);
    await frame();
    const after = await shoot(page);
    writeFileSync(resolve(screenshotsDir, 'cut-after.png'), after.png);
    // Where the forearm was, the body is now paper (light), and the picture changed there.
    for (const s of [0.55, 0.75, 0.9]) {
      const q = await toClient(alongArm(s));
      const [r, g, b] = pixel(after, q.x, q.y);
      expect(Math.min(r, g, b)).toBeGreaterThan(180);
      expect(boxDifference(before, after, q.x, q.y, 6)).toBeGreaterThan(3);
    }
    // The body far from the arm did not move (its right side, the head).
    for (const p of [{ x: 175 * S, y: 150 * S }, { x: 110 * S, y: 25 * S }]) {
      const q = await toClient(p);
      expect(boxDifference(before, after, q.x, q.y, 6)).toBeLessThan(2);
    }
    expect(errors).toEqual([]);
  }, 90_000);

  it('inner lines off, one cut stroke with the Cut tool does the same', async () => {
    await page.keyboard.press('r'); // reset the pose
    await page.click('#inner-lines');
    await waitReady(page);
    await page.keyboard.press('c');
    expect(await hone('tool')).toBe('cut');
    const stroke = armStroke();
    const first = await toClient({ x: stroke[0] * S, y: stroke[1] * S });
    await page.mouse.move(first.x, first.y);
    await page.mouse.down();
    for (let i = 2; i < stroke.length; i += 2) {
      // Intermediate points, so the stroke follows the arm's round end.
      const q = await toClient({ x: stroke[i] * S, y: stroke[i + 1] * S });
      await page.mouse.move(q.x, q.y, { steps: 3 });
    }
    await page.mouse.up();
    await waitReady(page);
    expect(await hone('state')).toBe('cut.idle');
    await page.keyboard.press('v');
    await expectArmPicked();
    await turn(forearm, 95, 16);
    await page.mouse.move(5, 845);
    await frame();
    const shot = await shoot(page);
    const q = await toClient(alongArm(0.75));
    const [r, g, b] = pixel(shot, q.x, q.y);
    expect(Math.min(r, g, b)).toBeGreaterThan(180);
    // Send back / bring to front are there for the picked part.
    expect(await page.isEnabled('#part-back')).toBe(true);
    await page.click('#part-back');
    await frame();
    expect(errors).toEqual([]);
  }, 90_000);
});
