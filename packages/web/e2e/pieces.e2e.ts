// Several pieces in the editor, in Debian's Chromium: a figure, a separate hat above its head and a speck of dust.
// With Pieces on both get skeletons (the speck is dropped); the hat is attached to the head bone, the head turns
// and the hat goes with it; undo takes the attachment back.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { editorSession, screenshotsDir, waitReady } from './harness.ts';
import { pixel, shoot } from './pixels.ts';
import { pageSteps, type P } from './pageSteps.ts';
import { attachHatToHead, blue, HAT_END, HAT_LEFT, hatPng, HEAD, S, speck, turnedAbout } from './hatScene.ts';

type Hone = {
  state: string;
  rig: { bones: number; joints: number } | null;
  pose: { type: string; pivotJoint?: number; angleDeg?: number }[];
  undoCount: number;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number; triangles?: number[] } | null;
  setLayer(name: string, on: boolean): void;
};
declare const window: Window & { __hone: Hone };

let page: Page;
const errors: string[] = [];
const session = editorSession(errors);
const { toClient, frame, skeleton, hover, turn, openPng } = pageSteps(() => page);
const hone = <K extends keyof Hone>(key: K) => page.evaluate((k) => JSON.parse(JSON.stringify(window.__hone[k as keyof Hone] ?? null)), key) as Promise<Hone[K]>;
const hatJoints = async () => (await skeleton()).joints.filter((j) => j.y < 40 * S);

beforeAll(async () => {
  page = await session.start();
  await openPng('hat.png', await hatPng(true));
}, 90_000);
afterAll(() => session.stop());

describe('several pieces in the editor', () => {
  it('Pieces off: the figure alone has a skeleton; on: the hat too, the speck none', async () => {
    expect(await hatJoints()).toEqual([]);
    await page.click('#pieces');
    await waitReady(page);
    const joints = (await skeleton()).joints;
    expect((await hatJoints()).length).toBeGreaterThanOrEqual(2);
    expect(joints.some((j) => j.y > 100 * S)).toBe(true);
    expect(joints.some((j) => Math.hypot(j.x - speck[0] * S, j.y - speck[1] * S) < 20 * S)).toBe(false);
    expect(await page.isEnabled('#attach-piece')).toBe(true);
  }, 60_000);

  it('a click on the hat picks a bone of the hat', async () => {
    const part = (await page.evaluate((p) => window.__hone.pick(p.x, p.y), HAT_END))!;
    const joints = (await skeleton()).joints;
    expect(joints[part.pivotJoint].y).toBeLessThan(40 * S);
    expect(joints[part.tipJoint].y).toBeLessThan(40 * S);
  });

  it('attach the hat to the head bone, turn the head: the hat moves with it; undo detaches', async () => {
    await page.evaluate(() => ['contour', 'triangles', 'axis', 'skeleton'].forEach((n) => window.__hone.setLayer(n, n === 'skeleton' || n === 'contour')));
    const bonesBefore = (await hone('rig'))!.bones;
    await attachHatToHead(page, { hover, frame });
    expect((await hone('rig'))!.bones).toBe(bonesBefore + 1);
    const restJoints = (await skeleton()).joints;
    const hatIds = restJoints.map((j, i) => (j.y < 40 * S ? i : -1)).filter((i) => i >= 0);
    const hatBefore = hatIds.map((i) => restJoints[i]);
    await page.mouse.move(5, 845);
    await frame();
    const before = await shoot(page);
    writeFileSync(resolve(screenshotsDir, 'pieces-before.png'), before.png);
    const hatAt = await toClient(HAT_LEFT);
    expect(blue(pixel(before, hatAt.x, hatAt.y))).toBe(true);
    await turn(HEAD, 35);
    const pose = await hone('pose');
    expect(pose).toHaveLength(1);
    expect(Math.abs(pose[0].angleDeg!)).toBeGreaterThan(20);
    // The hat's joints turned with the head: each moved, their distances to each other kept.
    const hatAfter = (await skeleton()).joints.filter((_, j) => hatIds.includes(j));
    hatAfter.forEach((j, i) => expect(Math.hypot(j.x - hatBefore[i].x, j.y - hatBefore[i].y)).toBeGreaterThan(10));
    const span = (js: P[]) => Math.hypot(js[0].x - js[js.length - 1].x, js[0].y - js[js.length - 1].y);
    expect(span(hatAfter)).toBeCloseTo(span(hatBefore), 6);
    await page.mouse.move(5, 845);
    await frame();
    const after = await shoot(page);
    writeFileSync(resolve(screenshotsDir, 'pieces.png'), after.png);
    // Where the hat's left end was is paper now; the hat is drawn where the head took it.
    const [r, g, b] = pixel(after, hatAt.x, hatAt.y);
    expect(Math.min(r, g, b)).toBeGreaterThan(200);
    const pivot = (await skeleton()).joints[pose[0].pivotJoint!];
    const q = await toClient(turnedAbout(pivot, pose[0].angleDeg!, HAT_LEFT));
    expect(blue(pixel(after, q.x, q.y))).toBe(true);
    // Undo the turn and the attachment: the head turned again leaves the hat in place.
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await frame();
    expect((await hone('rig'))!.bones).toBe(bonesBefore);
    await turn(HEAD, 35);
    await page.mouse.move(5, 845);
    await frame();
    const detached = await shoot(page);
    expect(blue(pixel(detached, hatAt.x, hatAt.y))).toBe(true);
    expect(errors).toEqual([]);
  }, 90_000);
});
