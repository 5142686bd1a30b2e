// Several pieces survive a save and a reload, in Debian's Chromium: Pieces on, the hat attached to the head bone;
// Save project writes the switch and the attachment; after a reload (the IndexedDB autosave) Pieces is on again, the
// hat still hangs on the head and turns with it; the downloaded file opened with Pieces off brings it all back too.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { editorSession, screenshotsDir, waitReady } from './harness.ts';
import { pixel, shoot } from './pixels.ts';
import { pageSteps, type P } from './pageSteps.ts';
import { attachHatToHead, blue, HAT_LEFT, hatPng, HEAD, S, turnedAbout } from './hatScene.ts';

type Hone = {
  rig: { bones: number; joints: number } | null;
  pose: { type: string; pivotJoint?: number; angleDeg?: number }[];
  notice: string;
  autosaves: number;
  picture: { name: string } | null;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number } | null;
};
declare const window: Window & { __hone: Hone };

let page: Page;
const errors: string[] = [];
const session = editorSession(errors);
const { toClient, frame, skeleton, hover, turn, openPng } = pageSteps(() => page);
const hone = <K extends keyof Hone>(key: K) => page.evaluate((k) => JSON.parse(JSON.stringify(window.__hone[k as keyof Hone] ?? null)), key) as Promise<Hone[K]>;

/** The hat's joints (above the head) move with a 35° turn of the head, and the hat's pixels with them. */
async function expectHatFollowsHead(shot: string): Promise<void> {
  const rest = (await skeleton()).joints;
  const hatIds = rest.map((j, i) => (j.y < 40 * S ? i : -1)).filter((i) => i >= 0);
  expect(hatIds.length).toBeGreaterThanOrEqual(2);
  await turn(HEAD, 35);
  const pose = await hone('pose');
  expect(pose.at(-1)!.type).toBe('rotate');
  const after = (await skeleton()).joints;
  for (const i of hatIds) expect(Math.hypot(after[i].x - rest[i].x, after[i].y - rest[i].y)).toBeGreaterThan(10);
  await page.mouse.move(5, 845);
  await frame();
  const picture = await shoot(page);
  writeFileSync(resolve(screenshotsDir, shot), picture.png);
  const at = await toClient(HAT_LEFT);
  expect(blue(pixel(picture, at.x, at.y))).toBe(false);
  const last = pose.at(-1)!;
  const pivot = after[last.pivotJoint!];
  const q = await toClient(turnedAbout(pivot, last.angleDeg!, HAT_LEFT));
  expect(blue(pixel(picture, q.x, q.y))).toBe(true);
}

let saved = '';
let bonesAttached = 0;

beforeAll(async () => {
  page = await session.start();
  await openPng('hat.png', await hatPng(false));
}, 90_000);
afterAll(() => session.stop());

describe('a project keeps the pieces and their attachment', () => {
  it('Pieces on, the hat attached to the head: Save project writes the switch and the attachment', async () => {
    await page.click('#pieces');
    await waitReady(page);
    const bonesBefore = (await hone('rig'))!.bones;
    await attachHatToHead(page, { hover, frame });
    bonesAttached = (await hone('rig'))!.bones;
    expect(bonesAttached).toBe(bonesBefore + 1);
    const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
    saved = readFileSync((await download.path())!, 'utf8');
    const file = JSON.parse(saved);
    expect(file.rig).toMatchObject({ pieces: true, holes: true, innerLines: true, minPieceArea: 0.02 });
    expect(file.attachments).toHaveLength(1);
    expect(file.attachments[0]).toMatchObject({ piece: 1, target: 0 });
    await page.waitForFunction(() => window.__hone.autosaves > 0, undefined, { timeout: 5000 });
    await page.waitForTimeout(600); // the last change's autosave
    expect(errors).toEqual([]);
  }, 90_000);

  it('after a reload the autosave brings back Pieces and the attachment: the hat follows the head', async () => {
    await page.reload();
    await waitReady(page, 60_000);
    await page.waitForFunction(() => window.__hone.picture?.name === 'hat.png');
    expect(await hone('notice')).toMatch(/restored your work/);
    expect(await page.isChecked('#pieces')).toBe(true);
    expect((await hone('rig'))!.bones).toBe(bonesAttached);
    await expectHatFollowsHead('pieces-reloaded.png');
    expect(errors).toEqual([]);
  }, 90_000);

  it('the saved file, opened with Pieces off, turns Pieces on and hangs the hat again', async () => {
    await page.click('#pieces');
    await waitReady(page);
    expect(await page.isChecked('#pieces')).toBe(false);
    expect((await hone('rig'))!.bones).toBeLessThan(bonesAttached);
    await page.setInputFiles('#file', { name: 'hat.hone.json', mimeType: 'application/json', buffer: Buffer.from(saved) });
    await page.waitForFunction(() => window.__hone.picture?.name === 'hat');
    await waitReady(page);
    expect(await page.isChecked('#pieces')).toBe(true);
    expect((await hone('rig'))!.bones).toBe(bonesAttached);
    await expectHatFollowsHead('pieces-opened.png');
    expect(errors).toEqual([]);
  }, 90_000);
});
