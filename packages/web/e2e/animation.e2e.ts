// Animation, projects and exports in the editor, in Debian's Chromium: presets, keys, scrubbing, onion skin,
// save / open / autosave, a damaged project, GIF export and Cancel.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import sharp from 'sharp';
import { editorSession, screenshotsDir, waitReady } from './harness.ts';
import { shoot, type Shot } from './pixels.ts';
import { pageSteps, type P } from './pageSteps.ts';

type Anim = { name: string; duration: number; fps: number; loop: boolean; boneCount: number; rotations: { bone: number; keys: { time: number; angle: number; easing: string }[] }[]; figure: unknown[] };
type Hone = {
  ready: boolean; busy: boolean; anglesDeg: number[] | null; animation: Anim | null; time: number; playing: boolean;
  pose: { type: string; bone?: number; angleDeg?: number }[]; notice: string; errorText: string; autosaves: number; undoCount: number;
  picture: { name: string; kind: string } | null;
  exportState: { status: string; progress: { done: number; total: number }; files: { name: string; size: number }[] };
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number } | null;
  setTime(t: number): void;
  play(on: boolean): void;
  timelinePoint(t: number, row?: number): P;
  setDeformMode(mode: 'jointed' | 'smooth' | 'rigid'): void;
};
declare const window: Window & { __hone: Hone };

const screenshots = screenshotsDir;
let page: Page;
let savedText = '';
const errors: string[] = [];
const hone = <K extends keyof Hone>(key: K) => page.evaluate((k) => JSON.parse(JSON.stringify(window.__hone[k as keyof Hone] ?? null)), key) as Promise<Hone[K]>;
const { frame, toClient, skeleton: skeletonNow, dragTo } = pageSteps(() => page);

/** Pixels of the stage (the canvas area) that differ by more than 30 in some channel. */
async function changedPixels(a: Shot, b: Shot): Promise<number> {
  const box = (await page.locator('#stage').boundingBox())!;
  let n = 0;
  for (let y = Math.ceil(box.y); y < box.y + box.height; y++) {
    for (let x = Math.ceil(box.x); x < box.x + box.width; x++) {
      const k = 4 * (y * a.width + x);
      if (Math.abs(a.data[k] - b.data[k]) > 30 || Math.abs(a.data[k + 1] - b.data[k + 1]) > 30 || Math.abs(a.data[k + 2] - b.data[k + 2]) > 30) n++;
    }
  }
  return n;
}

/** Drags the limb whose end joint is farthest left by `deg` degrees about its pivot; returns the bone turned. */
async function turnLeftLimb(deg: number): Promise<number> {
  const sk = (await page.evaluate(() => window.__hone.skeleton()))!;
  const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0).sort((a, b) => a.x - b.x);
  const tip = ends[0];
  const k = sk.bones.findIndex((j) => j === tip.i);
  const other = sk.joints[sk.bones[k % 2 === 0 ? k + 1 : k - 1]];
  const at = { x: tip.x + 0.3 * (other.x - tip.x), y: tip.y + 0.3 * (other.y - tip.y) };
  const picked = (await page.evaluate((q) => window.__hone.pick(q.x, q.y), at))!;
  const pivot = sk.joints[picked.pivotJoint];
  const c = await toClient(at);
  const p = await toClient(pivot);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const r = Math.hypot(c.x - p.x, c.y - p.y);
  const a0 = Math.atan2(c.y - p.y, c.x - p.x);
  for (let s = 1; s <= 10; s++) await page.mouse.move(p.x + r * Math.cos(a0 + ((deg * Math.PI) / 180) * (s / 10)), p.y + r * Math.sin(a0 + ((deg * Math.PI) / 180) * (s / 10)));
  await page.mouse.up();
  return picked.bone;
}

/** Clicks the timeline at time t (row 0: the ruler-side "all keys" row; -1: the ruler). */
async function clickTimeline(t: number, row = -1) {
  const p = await page.evaluate((q) => window.__hone.timelinePoint(q.t, q.row), { t, row });
  await page.mouse.click(p.x, p.y);
}

const session = editorSession(errors);
beforeAll(async () => {
  page = await session.start();
});
afterAll(() => session.stop());

describe('animation in the editor', () => {
  it('the wave preset plays: the pose changes over time, in state and in pixels', async () => {
    await page.selectOption('#tl-motion', 'wave');
    const a = (await hone('animation'))!;
    expect(a.name).toBe('wave');
    expect(a.rotations.length).toBeGreaterThan(0);
    expect(await hone('notice')).toMatch(/^wave applied/);
    await page.click('#tl-play');
    expect(await hone('playing')).toBe(true);
    const samples: { t: number; angles: number[]; shot: Shot }[] = [];
    for (let i = 0; i < 3; i++) {
      await page.waitForTimeout(230);
      const [t, angles] = await page.evaluate(() => [window.__hone.time, window.__hone.anglesDeg!] as const);
      samples.push({ t, angles, shot: await shoot(page) });
    }
    await page.click('#tl-play');
    expect(await hone('playing')).toBe(false);
    expect(new Set(samples.map((s) => s.t.toFixed(3))).size).toBe(3); // the clock moved
    const bone = a.rotations[0].bone;
    const spread = Math.max(...samples.map((s) => s.angles[bone])) - Math.min(...samples.map((s) => s.angles[bone]));
    const anyChange = Math.max(...a.rotations.map((r) => Math.abs(samples[0].angles[r.bone] - samples[1].angles[r.bone]) + Math.abs(samples[1].angles[r.bone] - samples[2].angles[r.bone])));
    expect(anyChange).toBeGreaterThan(3); // degrees
    void spread;
    expect(await changedPixels(samples[0].shot, samples[1].shot)).toBeGreaterThan(200);
    expect(await changedPixels(samples[1].shot, samples[2].shot)).toBeGreaterThan(200);
    // Screenshot for the README: paused mid-wave, onion skin of the keys either side, a key selected.
    await page.evaluate(() => window.__hone.setTime(0.3));
    await clickTimeline(0.5, 0);
    await page.mouse.move(5, 5);
    await frame();
    writeFileSync(resolve(screenshots, 'timeline.png'), (await shoot(page)).png);
    expect(errors).toEqual([]);
  });

  it('two keys set by hand interpolate when scrubbed; easing per key; undo', async () => {
    await page.click('#new');
    await page.waitForFunction(() => window.__hone.ready && window.__hone.animation === null && window.__hone.picture?.kind === 'sample');
    const bone = await turnLeftLimb(30);
    const a0 = (await hone('anglesDeg'))![bone];
    expect(Math.abs(a0)).toBeGreaterThan(10);
    await setKey(); // key at 0
    let anim = (await hone('animation'))!;
    expect(anim.rotations.find((r) => r.bone === bone)!.keys.map((k) => k.time)).toEqual([0]);
    expect(await hone('pose')).toEqual([]); // the edit became a key
    await clickTimeline(1); // scrub on the ruler to 1 s
    expect(await hone('time')).toBeCloseTo(1, 1);
    await turnLeftLimb(30);
    const a1 = (await hone('anglesDeg'))![bone];
    expect(Math.abs(a1 - a0)).toBeGreaterThan(15);
    await setKey();
    anim = (await hone('animation'))!;
    const track = anim.rotations.find((r) => r.bone === bone)!;
    expect(track.keys.length).toBe(2);
    const t1 = track.keys[1].time;
    // Scrub (drag on the ruler) to half-way: the angle is half-way (linear easing).
    const from = await page.evaluate(() => window.__hone.timelinePoint(0, -1));
    const to = await page.evaluate((t) => window.__hone.timelinePoint(t, -1), t1 / 2);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move((from.x + to.x) / 2, to.y, { steps: 3 });
    await page.mouse.move(to.x, to.y, { steps: 3 });
    await page.mouse.up();
    const tMid = await hone('time');
    expect(tMid).toBeCloseTo(t1 / 2, 1);
    const expected = a0 + (a1 - a0) * (tMid / t1);
    expect((await hone('anglesDeg'))![bone]).toBeCloseTo(expected, 1);
    // Select the first key (all-keys row) and make it a step: the angle holds until the next key.
    await clickTimeline(0, 0);
    expect(await hone('time')).toBe(0);
    await page.selectOption('#tl-easing', 'step');
    await page.evaluate((t) => window.__hone.setTime(t), tMid);
    expect((await hone('anglesDeg'))![bone]).toBeCloseTo(a0, 3);
    await page.keyboard.press('Control+z');
    expect((await hone('anglesDeg'))![bone]).toBeCloseTo(expected, 1);
    expect(errors).toEqual([]);
  });

  it('Save project downloads a project; after a reload the autosave restores pose and animation', async () => {
    const before = (await hone('animation'))!;
    const tMid = await hone('time');
    const anglesBefore = (await hone('anglesDeg'))!;
    const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
    expect(download.suggestedFilename()).toMatch(/\.hone\.json$/);
    savedText = readFileSync((await download.path())!, 'utf8');
    const file = JSON.parse(savedText);
    expect(file.format).toBe('hone-project');
    expect(file.animation.rotations).toEqual(before.rotations);
    await page.waitForFunction(() => window.__hone.autosaves > 0, undefined, { timeout: 5000 });
    await page.waitForTimeout(500); // the last change's autosave
    await page.reload();
    await waitReady(page, 60_000);
    expect(await hone('notice')).toMatch(/restored your work/);
    const after = (await hone('animation'))!;
    expect(after.rotations).toEqual(before.rotations);
    expect(after.duration).toBe(before.duration);
    await page.evaluate((t) => window.__hone.setTime(t), tMid);
    const anglesAfter = (await hone('anglesDeg'))!;
    anglesAfter.forEach((v, i) => expect(v).toBeCloseTo(anglesBefore[i], 6));
    expect(errors).toEqual([]);
  });

  it('a damaged or foreign project is refused with a clear message and the work stays', async () => {
    const before = await hone('animation');
    const undo = await hone('undoCount');
    const picture = await hone('picture');
    const tries = [
      { name: 'broken.hone.json', text: savedText.slice(0, Math.floor(savedText.length / 2)), words: /not valid JSON/ },
      { name: 'other.json', text: '{"name": "someone else\'s file", "version": 3}', words: /Hone project/ },
      { name: 'bad-anim.hone.json', text: savedText.replace(/"duration":\s*([\d.]+)/, '"duration": -$1'), words: /animation\.duration/ },
    ];
    for (const t of tries) {
      await page.setInputFiles('#file', { name: t.name, mimeType: 'application/json', buffer: Buffer.from(t.text) });
      await page.locator('#error').waitFor({ state: 'visible', timeout: 5000 });
      // The message is filled in once the file is read (once it was still empty when the box showed).
      await page.waitForFunction(() => (document.getElementById('error-text')?.textContent ?? '') !== '', undefined, { timeout: 5000 });
      const text = (await page.locator('#error-text').textContent())!;
      expect(text, t.name).toMatch(/cannot be opened as a Hone project/);
      expect(text, t.name).toMatch(t.words);
      expect(text).toMatch(/unchanged/);
      expect(await hone('animation')).toEqual(before);
      expect(await hone('picture')).toEqual(picture);
      expect(await hone('undoCount')).toBe(undo);
      await page.click('#error-close');
      await page.locator('#error').waitFor({ state: 'hidden', timeout: 5000 });
    }
    // The good file opens (Open accepts .hone.json).
    await page.setInputFiles('#file', { name: 'mine.hone.json', mimeType: 'application/json', buffer: Buffer.from(savedText) });
    await page.waitForFunction(() => window.__hone.picture?.name === 'mine' && window.__hone.ready);
    expect((await hone('animation'))!.rotations).toEqual(before!.rotations);
  });

  it('exports a GIF from the editor in the worker, and Cancel stops an export', async () => {
    await page.keyboard.press('e');
    await page.locator('#export-dialog').waitFor({ state: 'visible' });
    await page.selectOption('#export-format', 'gif');
    await page.fill('#export-width', '160');
    await page.fill('#export-height', '160');
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.click('#export-go')]);
    expect(download.suggestedFilename()).toMatch(/\.gif$/);
    const bytes = readFileSync((await download.path())!);
    expect(bytes.subarray(0, 6).toString('latin1')).toBe('GIF89a');
    const meta = await sharp(bytes, { animated: true }).metadata();
    const anim = (await hone('animation'))!;
    expect(meta.width).toBe(160);
    expect(meta.pages).toBe(Math.round(anim.duration * anim.fps));
    expect(meta.pages).toBeGreaterThan(1);
    expect((await hone('exportState')).status).toBe('done');
    // The preview shows the jointed skin (the default), and so does the export: nothing to explain.
    expect(await hone('notice')).toMatch(/^exported 1 file\(s\) in [\d.]+ s$/);

    // Smooth in the preview: the export tries smooth skinning, and on char1 falls back to rigid parts, saying why.
    await page.evaluate(() => window.__hone.setDeformMode('smooth'));
    await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.click('#export-go')]);
    expect(await hone('notice')).toMatch(/^exported 1 file\(s\) in [\d.]+ s \(smooth skinning (lags a limb end \d+ px behind its bone|folds \d+ triangles).*rigid parts used\)$/);
    await page.evaluate(() => window.__hone.setDeformMode('rigid'));

    // A big PNG sequence, cancelled while it renders: it stops, nothing is offered, the page stays live.
    await page.selectOption('#export-format', 'png-sequence');
    await page.fill('#export-width', '2048');
    await page.fill('#export-height', '2048');
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.click('#export-go');
    await page.waitForFunction(() => window.__hone.exportState.progress.done >= 1 && window.__hone.exportState.progress.total > 1, undefined, { timeout: 60_000 });
    await page.locator('#export-cancel').waitFor({ state: 'visible' });
    await page.click('#export-cancel');
    const st = await hone('exportState');
    expect(st.status).toBe('cancelled');
    expect(st.progress.done).toBeLessThan(st.progress.total);
    await page.waitForTimeout(600);
    expect(downloads).toBe(0);
    expect(await page.locator('#export-links a').count()).toBe(0);
    expect(await page.locator('#export-cancel').isHidden()).toBe(true);
    await page.click('#export-close');
    expect(await hone('notice')).toMatch(/cancelled/);
    expect(errors).toEqual([]);
  });

  it('IK keys play: halfway between two keys the hand is at the halfway target (the chain re-solved, not the angles blended)', async () => {
    await page.click('#new');
    await page.waitForFunction(() => window.__hone.ready && window.__hone.animation === null && window.__hone.picture?.kind === 'sample');
    await page.waitForFunction(() => !window.__hone.busy && window.__hone.skeleton() !== null);
    await page.keyboard.press('i');
    const { hand, base, joints } = await arm();
    // Two targets on a circle about the shoulder, 50° apart: the straight way between them passes well inside the
    // arc that blending the two keys' angles would follow.
    const around = (deg: number, t: number) => {
      const dx = joints[hand].x - joints[base].x, dy = joints[hand].y - joints[base].y, a = (deg * Math.PI) / 180;
      return { x: joints[base].x + t * (Math.cos(a) * dx - Math.sin(a) * dy), y: joints[base].y + t * (Math.sin(a) * dx + Math.cos(a) * dy) };
    };
    await dragTo(joints[hand], around(-25, 0.8));
    await frame();
    await setKey();
    await page.evaluate(() => window.__hone.setTime(1));
    // Drawn at the new time before the second drag grabs the hand (a drag pressed on a stale frame missed it once).
    await frame();
    await dragTo((await skeletonNow()).joints[hand], around(25, 0.8));
    await frame();
    await setKey();
    const a = (await page.evaluate(() => window.__hone.animation))! as unknown as { ikTargets: { id: number; keys: { time: number; x: number; y: number }[] }[] };
    expect(a.ikTargets.map((t) => t.id)).toEqual([hand]);
    const [k0, k1] = a.ikTargets[0].keys;
    expect([k0.time, k1.time]).toEqual([0, 1]);
    expect(Math.hypot(k1.x - k0.x, k1.y - k0.y)).toBeGreaterThan(30);
    await page.evaluate(() => window.__hone.setTime(0.5));
    const mid = (await skeletonNow()).joints[hand];
    expect(Math.hypot(mid.x - (k0.x + k1.x) / 2, mid.y - (k0.y + k1.y) / 2)).toBeLessThan(0.5);
    // At the keys the hand is where it was keyed.
    await page.evaluate(() => window.__hone.setTime(1));
    const end = (await skeletonNow()).joints[hand];
    expect(Math.hypot(end.x - k1.x, end.y - k1.y)).toBeLessThan(0.5);
    expect(errors).toEqual([]);
  });

  it('ARAP keys play: halfway between two keys the dragged point is at the halfway target and the pins hold', async () => {
    await page.click('#new');
    await page.waitForFunction(() => window.__hone.ready && window.__hone.animation === null && window.__hone.picture?.kind === 'sample');
    await page.waitForFunction(() => !window.__hone.busy && window.__hone.skeleton() !== null);
    await page.keyboard.press('a');
    const { hand, joints } = await arm();
    const sk = await skeletonNow();
    const pinAt = sk.joints.filter((j, i) => j.kind === 0 && i !== hand && Math.hypot(j.x - joints[hand].x, j.y - joints[hand].y) > 150);
    for (const p of pinAt) {
      const c = await toClient(p);
      await page.mouse.click(c.x, c.y);
    }
    const pins = await hone('pins' as keyof Hone) as unknown as number[];
    expect(pins.length).toBe(pinAt.length);
    const handle = await page.evaluate((q) => (window.__hone as unknown as { nearestVertex(x: number, y: number): number }).nearestVertex(q.x, q.y), joints[hand]);
    const deformed = (ids: number[]) => page.evaluate((v) => (window.__hone as unknown as { deformed(ids: number[]): P[] }).deformed(v), ids);
    await dragTo(joints[hand], { x: joints[hand].x + 20, y: joints[hand].y - 30 });
    await setKey();
    await page.evaluate(() => window.__hone.setTime(1));
    const at1 = (await deformed([handle]))[0];
    await dragTo(at1, { x: at1.x + 30, y: at1.y - 30 });
    await setKey();
    const a = (await page.evaluate(() => window.__hone.animation))! as unknown as { pins: { id: number; anchor: [number, number]; keys: { time: number; x: number; y: number }[] }[] };
    expect(a.pins).toHaveLength(pins.length + 1);
    const dragged = a.pins.find((t) => Math.hypot(t.keys[1].x - t.keys[0].x, t.keys[1].y - t.keys[0].y) > 20)!;
    const [k0, k1] = dragged.keys;
    expect([k0.time, k1.time]).toEqual([0, 1]);
    await page.evaluate(() => window.__hone.setTime(0.5));
    const mid = (await deformed([handle]))[0];
    expect(Math.hypot(mid.x - (k0.x + k1.x) / 2, mid.y - (k0.y + k1.y) / 2)).toBeLessThan(0.5);
    await page.mouse.move(5, 5);
    await frame();
    writeFileSync(resolve(screenshots, 'arap-keys.png'), (await shoot(page)).png);
    const held = await deformed(pins);
    for (const p of held) {
      const track = a.pins.find((t) => Math.hypot(t.keys[0].x - p.x, t.keys[0].y - p.y) < 0.5);
      expect(track, 'a pin holds its keyed place').toBeDefined();
    }
    // Saved and opened again, the project keeps the pins (as places) and the keyed pins.
    const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
    const file = JSON.parse(readFileSync((await download.path())!, 'utf8'));
    expect(file.version).toBe(2);
    expect(file.pins).toHaveLength(pins.length);
    expect(file.animation.pins).toEqual(a.pins);
    await page.setInputFiles('#file', { name: 'pins.hone.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(file)) });
    await page.waitForFunction(() => window.__hone.picture?.name === 'pins' && window.__hone.ready);
    expect(await hone('pins' as keyof Hone)).toEqual(pins);
    await page.evaluate(() => window.__hone.setTime(0.5));
    const again = (await deformed([handle]))[0];
    expect(Math.hypot(again.x - mid.x, again.y - mid.y)).toBeLessThan(1e-6);
    expect(errors).toEqual([]);
  });

  it('exports a 2048² picture at full size: 2048-wide frames with the full-resolution pixels', async () => {
    // A sprite blown up to 2048 px, painted white with a 1-px black line every 7th column: the 1024-px analysis copy
    // halves each line into a pale grey (never below ~128), so only frames drawn from the full picture have dark pixels.
    const sprite = resolve(import.meta.dirname, '../../../../shared/data/kenney/player_walk1.png');
    const { data } = await sharp(sprite).ensureAlpha().resize(2048, 2048, { kernel: 'nearest', fit: 'contain', background: { r: 0, g: 0, b: 0, alpha: 0 } }).raw().toBuffer({ resolveWithObject: true });
    for (let p = 0; p < 2048 * 2048; p++) {
      if (data[4 * p + 3] < 128) continue;
      const v = (p % 2048) % 7 === 0 ? 0 : 255;
      data[4 * p] = data[4 * p + 1] = data[4 * p + 2] = v;
      data[4 * p + 3] = 255;
    }
    const big = await sharp(data, { raw: { width: 2048, height: 2048, channels: 4 } }).png({ compressionLevel: 1 }).toBuffer();
    await page.setInputFiles('#file', { name: 'checker.png', mimeType: 'image/png', buffer: big });
    await page.waitForFunction(() => window.__hone.picture?.name === 'checker.png' && window.__hone.ready, undefined, { timeout: 60_000 });
    await page.selectOption('#tl-motion', 'sway');
    await page.fill('#tl-fps', '1');
    await page.dispatchEvent('#tl-fps', 'change');
    await page.fill('#tl-duration', '1');
    await page.dispatchEvent('#tl-duration', 'change');
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('e');
    await page.locator('#export-dialog').waitFor({ state: 'visible' });
    await page.selectOption('#export-format', 'png-sequence');
    await page.fill('#export-width', '2048');
    await page.fill('#export-height', '2048');
    await page.click('#export-go');
    await page.waitForFunction(() => window.__hone.exportState.status === 'done', undefined, { timeout: 120_000 });
    const first = await page.evaluate(async () => {
      const a = document.querySelector<HTMLAnchorElement>('#export-links a')!;
      const bytes = new Uint8Array(await (await fetch(a.href)).arrayBuffer());
      let s = '';
      for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return btoa(s);
    });
    await page.click('#export-close');
    const frame = await sharp(Buffer.from(first, 'base64')).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
    expect(frame.info.width).toBe(2048);
    expect(frame.info.height).toBe(2048);
    // Share of the character's pixels (opaque, not at its edge) that are dark: the lines, drawn at full resolution.
    let dark = 0, count = 0;
    const px = frame.data;
    for (let y = 0; y < 2048; y += 2) {
      for (let x = 1; x < 2047; x++) {
        const o = 4 * (y * 2048 + x);
        if (px[o + 3] < 255 || px[o - 1] < 255 || px[o + 7] < 255) continue;
        count++;
        if (px[o] < 100) dark++;
      }
    }
    expect(count).toBeGreaterThan(100_000);
    expect(dark / count).toBeGreaterThan(0.03);
    expect(errors).toEqual([]);
  });
});

/** The sample's left two-bone arm: base → elbow → hand (joint ids) and the posed joints. */
async function arm() {
  const h = (await page.evaluate(() => (window.__hone as unknown as { hierarchy: { jointParent: number[] } }).hierarchy))!;
  const sk = await skeletonNow();
  const hands = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0 && h.jointParent[j.i] >= 0 && h.jointParent[h.jointParent[j.i]] >= 0);
  hands.sort((a, b) => a.x - b.x);
  const hand = hands[0].i;
  const elbow = h.jointParent[hand];
  return { hand, elbow, base: h.jointParent[elbow], joints: sk.joints };
}

/**
 * Presses S (set key) and waits until the editor has taken it (one more undoable command): a key press travels
 * the input queue while `page.evaluate` (setTime, reads) does not, so without the wait a following setTime can
 * reach the page before the key does.
 */
async function setKey(): Promise<void> {
  const before = await page.evaluate(() => window.__hone.undoCount);
  await page.keyboard.press('s');
  await page.waitForFunction((u) => window.__hone.undoCount > u, before);
}
