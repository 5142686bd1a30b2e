// The newcomer's path through the editor, in Debian's Chromium: sample, pose, undo/redo, open, draw, failures.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { readdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import sharp from 'sharp';
import { dataDir, editorSession, screenshotsDir } from './harness.ts';
import { boxDifference, pixel, shoot } from './pixels.ts';

type Hone = {
  ready: boolean; busy: boolean; state: string; tool: string;
  picture: { name: string; width: number; height: number; kind: string } | null;
  rig: { joints: number; bones: number; ends: number; branches: number; triangles: number; source: string; width: number; height: number; analysisScale: number } | null;
  pose: { bone: number; pivotJoint: number; angleDeg: number; regionSize: number }[];
  hoveredRegion: number[] | null;
  hover: { bone: number; pivotJoint: number; tipJoint: number; fallback: boolean; size: number } | null;
  lastError: { code: string; message: string } | null;
  errorText: string; undoCount: number; redoCount: number; detail: number;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): { x: number; y: number };
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number; triangles: number[] } | null;
  setLayer(name: string, on: boolean): void;
  setDeformMode(mode: 'jointed' | 'smooth' | 'rigid'): void;
};
declare const window: Window & { __hone: Hone };

const screenshots = screenshotsDir;
let page: Page;
const errors: string[] = [];
const toClient = (p: { x: number; y: number }) => page.evaluate((q) => window.__hone.toClient(q.x, q.y), { x: p.x, y: p.y });
const pick = (p: { x: number; y: number }) => page.evaluate((q) => window.__hone.pick(q.x, q.y), { x: p.x, y: p.y });
const skeleton = () => page.evaluate(() => window.__hone.skeleton());
const state = () => page.evaluate(() => JSON.parse(JSON.stringify({ ...window.__hone, rig: window.__hone.rig, pose: window.__hone.pose, picture: window.__hone.picture, lastError: window.__hone.lastError, hover: window.__hone.hover, errorText: window.__hone.errorText, undoCount: window.__hone.undoCount, state: window.__hone.state })) as Hone);
const layers = (on: boolean) => page.evaluate((v) => ['contour', 'triangles', 'axis', 'skeleton'].forEach((l) => window.__hone.setLayer(l, v)), on);
const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** A limb of the current rig: an end joint, the bone's other joint, and a point on the bone near the tip. */
async function limb(preferLeft = true) {
  const sk = (await skeleton())!;
  const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0);
  ends.sort((a, b) => (preferLeft ? a.x - b.x : b.x - a.x));
  const tip = ends[0];
  const k = sk.bones.findIndex((j) => j === tip.i);
  const other = sk.joints[sk.bones[k % 2 === 0 ? k + 1 : k - 1]];
  const at = { x: tip.x + 0.3 * (other.x - tip.x), y: tip.y + 0.3 * (other.y - tip.y) };
  const far = ends.reduce((best, j) => (Math.hypot(j.x - tip.x, j.y - tip.y) > Math.hypot(best.x - tip.x, best.y - tip.y) ? j : best));
  return { tip, other, at, far };
}

/** Presses at image point `from` and drags around `pivot` by `deg` degrees (clockwise on screen), in steps. */
async function dragAround(from: { x: number; y: number }, pivot: { x: number; y: number }, deg: number) {
  const c = await toClient(from);
  const p = await toClient(pivot);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const r = Math.hypot(c.x - p.x, c.y - p.y);
  const a0 = Math.atan2(c.y - p.y, c.x - p.x);
  for (let k = 1; k <= 12; k++) {
    const a = a0 + ((deg * Math.PI) / 180) * (k / 12);
    await page.mouse.move(p.x + r * Math.cos(a), p.y + r * Math.sin(a));
  }
  await page.mouse.up();
}

async function away() {
  await page.mouse.move(5, 845); // the status line: off the canvas
  await frame();
}

const session = editorSession(errors);
beforeAll(async () => {
  page = await session.start();
});
afterAll(() => session.stop());

describe('the newcomer’s path', () => {
  it('opens on the bundled sample with its skeleton drawn', async () => {
    const s = await state();
    expect(s.picture?.kind).toBe('sample');
    expect(s.rig!.source).toBe('ink');
    expect(s.rig!.ends).toBeGreaterThanOrEqual(5);
    expect(s.rig!.ends).toBeLessThanOrEqual(10);
    expect(s.rig!.branches).toBeGreaterThanOrEqual(1);
    await frame();
    const shot = await shoot(page);
    writeFileSync(resolve(screenshots, 'sample-before.png'), shot.png);
    // The end joints are drawn as red dots where the skeleton says they are.
    const sk = (await skeleton())!;
    let red = 0;
    for (const j of sk.joints.filter((j) => j.kind === 0)) {
      const c = await toClient(j);
      const [r, g, b] = pixel(shot, c.x, c.y);
      if (r > 180 && g < 110 && b < 120) red++;
    }
    expect(red).toBe(s.rig!.ends);
    expect(errors).toEqual([]);
  });

  it('hover shows the region a click moves; a drag turns the limb; the pose stays; undo and redo', async () => {
    // The paper's rigid region mode, the editor's default (smooth skinning is tested in deform.e2e.ts: core's
    // smooth weights leave a forearm's tip almost still on char1, see the report), so this walk, which asserts the
    // paper's behaviour pixel by pixel, runs in "Rigid (paper)".
    await page.evaluate(() => window.__hone.setDeformMode('rigid'));
    const { tip, other, at, far } = await limb(true);
    const c = await toClient(at);
    await page.mouse.move(c.x, c.y);
    await frame();
    let s = await state();
    expect(s.state).toBe('pose.hovering');
    const picked = (await pick(at))!;
    expect(s.hover!.size).toBe(picked.triangles.length);
    expect(s.hover!.size).toBeGreaterThan(0);
    expect(s.rig!.triangles - s.hover!.size).toBeGreaterThan(s.hover!.size); // a limb, not the body
    await away();
    await layers(false);
    await frame();
    const before = await shoot(page);
    await page.evaluate(() => ['contour', 'skeleton'].forEach((l) => window.__hone.setLayer(l, true)));
    const sk = (await skeleton())!;
    const pivot = sk.joints[picked.pivotJoint];
    await dragAround(at, pivot, 40);
    s = await state();
    expect(s.pose).toHaveLength(1);
    expect(s.pose[0].angleDeg).toBeCloseTo(40, 0);
    expect(s.pose[0].pivotJoint).toBe(picked.pivotJoint);
    expect(s.pose[0].regionSize).toBe(picked.triangles.length);
    expect(s.state).toBe('pose.hovering');
    // The tip joint turned about the pivot by 40°.
    const tipNow = (await skeleton())!.joints[picked.tipJoint];
    const turned = Math.atan2(tipNow.y - pivot.y, tipNow.x - pivot.x) - Math.atan2(sk.joints[picked.tipJoint].y - pivot.y, sk.joints[picked.tipJoint].x - pivot.x);
    expect(((turned * 180) / Math.PI + 360) % 360).toBeCloseTo(40, 0);
    await away();
    await layers(false);
    await frame();
    const after = await shoot(page);
    const tipC = await toClient(tip);
    const farC = await toClient(far);
    expect(boxDifference(before, after, tipC.x, tipC.y, 10)).toBeGreaterThan(8); // the limb's pixels moved
    expect(boxDifference(before, after, farC.x, farC.y, 10)).toBeLessThan(1); // far pixels did not
    void other;

    // Undo: back to the rest pose, pixels as before; redo: the same pose again.
    await page.keyboard.press('Control+z');
    await frame();
    s = await state();
    expect(s.pose).toHaveLength(0);
    const undone = await shoot(page);
    expect(boxDifference(before, undone, tipC.x, tipC.y, 10)).toBeLessThan(1);
    await page.keyboard.press('Control+Shift+z');
    await frame();
    s = await state();
    expect(s.pose.map((p) => Math.round(p.angleDeg))).toEqual([40]);
    const redone = await shoot(page);
    expect(boxDifference(after, redone, tipC.x, tipC.y, 10)).toBeLessThan(1);

    // Pose a second part (the other side), then save the posed picture with its skeleton for the README.
    const right = await limb(false);
    const pr = (await pick(right.at))!;
    const pivotR = (await skeleton())!.joints[pr.pivotJoint];
    await dragAround(right.at, pivotR, -35);
    s = await state();
    expect(s.pose.map((p) => Math.round(p.angleDeg))).toEqual([40, -35]);
    await page.evaluate(() => ['contour', 'skeleton'].forEach((l) => window.__hone.setLayer(l, true)));
    await away();
    writeFileSync(resolve(screenshots, 'sample-after.png'), (await shoot(page)).png);
    await page.keyboard.press('Control+y');
    expect((await state()).pose).toHaveLength(2);
    await page.keyboard.press('r');
    expect((await state()).pose).toHaveLength(0);
    await page.keyboard.press('Control+z');
    expect((await state()).pose).toHaveLength(2);
    await page.evaluate(() => window.__hone.setDeformMode('smooth'));
    expect(errors).toEqual([]);
  });

  it('the detail slider re-runs the pipeline live', async () => {
    const t0 = (await state()).rig!.triangles;
    await page.locator('#detail').fill('0.1');
    await page.waitForFunction(() => window.__hone.detail === 0.1 && !window.__hone.busy);
    const coarse = (await state()).rig!.triangles;
    await page.locator('#detail').fill('0.9');
    await page.waitForFunction(() => window.__hone.detail === 0.9 && !window.__hone.busy);
    const fine = (await state()).rig!.triangles;
    expect(coarse).toBeLessThan(fine);
    expect(coarse).toBeLessThanOrEqual(t0);
    await page.locator('#detail').fill('0.5');
    await page.waitForFunction(() => window.__hone.detail === 0.5 && !window.__hone.busy);
  });

  it('each kenney sprite opens through the file input and gets a skeleton', async () => {
    const files = readdirSync(dataDir + 'kenney').filter((f) => f.endsWith('.png')).sort();
    expect(files.length).toBeGreaterThanOrEqual(12);
    for (const f of files) {
      await page.setInputFiles('#file', resolve(dataDir, 'kenney', f));
      await page.waitForFunction((name) => window.__hone.picture?.name === name && window.__hone.ready, f, { timeout: 20_000 });
      const s = await state();
      expect(s.lastError, f).toBeNull();
      expect(s.rig!.source, f).toBe('alpha');
      expect(s.rig!.bones, f).toBeGreaterThanOrEqual(1);
      expect(s.rig!.ends, f).toBeGreaterThanOrEqual(2);
    }
    expect(errors).toEqual([]);
  });

  it('an outline drawn with the pen gets a skeleton', async () => {
    await page.keyboard.press('p');
    expect((await state()).tool).toBe('pen');
    // A five-pointed star, drawn as one closed stroke.
    const centre = await toClient({ x: 40, y: 55 }); // kenney frame is 80×110: centre
    const pts: [number, number][] = [];
    const R = 300, r = 110;
    for (let k = 0; k <= 100; k++) {
      const a = -Math.PI / 2 + (k / 100) * 2 * Math.PI;
      const spoke = (k % 20) / 20;
      const rad = spoke < 0.5 ? R + (r - R) * (spoke * 2) : r + (R - r) * ((spoke - 0.5) * 2);
      pts.push([centre.x + rad * Math.cos(a) * 0.9, centre.y + rad * Math.sin(a) * 0.9]);
    }
    await page.mouse.move(...pts[0]);
    await page.mouse.down();
    for (const p of pts.slice(1)) await page.mouse.move(...p);
    await page.mouse.up();
    await page.waitForFunction(() => window.__hone.picture?.kind === 'stroke' && window.__hone.ready, undefined, { timeout: 20_000 });
    const s = await state();
    expect(s.rig!.source).toBe('stroke');
    expect(s.rig!.ends).toBeGreaterThanOrEqual(4);
    expect(s.rig!.ends).toBeLessThanOrEqual(6);
    await page.keyboard.press('v');
    // The drawn figure poses like a picture.
    const { at } = await limb(true);
    const pk = (await pick(at))!;
    const pivot = (await skeleton())!.joints[pk.pivotJoint];
    await dragAround(at, pivot, 30);
    expect((await state()).pose.map((p) => Math.round(p.angleDeg))).toEqual([30]);
    expect(errors).toEqual([]);
  });

  it('a 4096×4096 picture is analysed on a downscaled copy and shown at full resolution', async () => {
    const big = await sharp(resolve(dataDir, 'animated-drawings/characters/char1/texture.png')).resize(4096, 4096, { fit: 'fill' }).png().toBuffer();
    await page.setInputFiles('#file', { name: 'big.png', mimeType: 'image/png', buffer: big });
    await page.waitForFunction(() => window.__hone.picture?.name === 'big.png' && window.__hone.ready, undefined, { timeout: 60_000 });
    const s = await state();
    expect(s.lastError).toBeNull();
    expect(s.rig).toMatchObject({ width: 4096, height: 4096, source: 'ink', analysisScale: 0.25 });
    expect(s.rig!.ends).toBeGreaterThanOrEqual(4);
    // Joints come back in full-resolution pixels: spread over the picture, not squeezed into 1024.
    const sk = (await skeleton())!;
    expect(Math.max(...sk.joints.map((j) => j.x))).toBeGreaterThan(2048);
    expect(errors).toEqual([]);
  });

  it('failures are told in the page and leave the current work untouched', async () => {
    const before = await state();
    const tries: { name: string; mimeType: string; buffer: Buffer; code: string; words: RegExp }[] = [
      { name: 'notes.png', mimeType: 'image/png', buffer: Buffer.from('this is not a picture'), code: 'NOT_A_PICTURE', words: /not a picture/ },
      { name: 'blank.png', mimeType: 'image/png', buffer: await sharp({ create: { width: 200, height: 150, channels: 3, background: '#ffffff' } }).png().toBuffer(), code: 'NO_FOREGROUND|ALL_FOREGROUND', words: /No character found/ },
      { name: 'huge.png', mimeType: 'image/png', buffer: await sharp({ create: { width: 5000, height: 4000, channels: 3, background: '#ffffff' } }).png().toBuffer(), code: 'PICTURE_TOO_LARGE', words: /too large/ },
    ];
    for (const t of tries) {
      await page.setInputFiles('#file', { name: t.name, mimeType: t.mimeType, buffer: t.buffer });
      await page.waitForFunction(() => window.__hone.lastError !== null && !window.__hone.busy, undefined, { timeout: 20_000 });
      const s = await state();
      expect(s.lastError!.code, t.name).toMatch(new RegExp(`^(${t.code})$`));
      await page.locator('#error').waitFor({ state: 'visible', timeout: 5000 });
      const text = await page.locator('#error-text').textContent();
      expect(text).toMatch(t.words);
      expect(text).toMatch(/unchanged/);
      expect(s.picture).toEqual(before.picture);
      expect(s.pose).toEqual(before.pose);
      expect(s.undoCount).toBe(before.undoCount);
      await page.click('#error-close');
    }
  });

  it('a picture dropped on the page or pasted opens too', async () => {
    const bytes = [...(await sharp(resolve(dataDir, 'kenney', 'zombie_stand.png')).png().toBuffer())];
    await page.evaluate((b) => {
      const dt = new DataTransfer();
      dt.items.add(new File([new Uint8Array(b)], 'dropped.png', { type: 'image/png' }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, bytes);
    await page.waitForFunction(() => window.__hone.picture?.name === 'dropped.png' && window.__hone.ready);
    await page.evaluate((b) => {
      const dt = new DataTransfer();
      dt.items.add(new File([new Uint8Array(b)], 'pasted.png', { type: 'image/png' }));
      window.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
    }, bytes);
    await page.waitForFunction(() => window.__hone.picture?.name === 'pasted.png' && window.__hone.ready);
    expect((await state()).rig!.ends).toBeGreaterThanOrEqual(2);
    expect(errors).toEqual([]);
  });
});
