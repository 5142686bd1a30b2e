// Bench: script time per frame while dragging (FK with the jointed default and with smooth skinning, FK turning an
// upper arm into the body, IK, ARAP), in Chromium, on a 2048×2048 picture.
// Run: npx tsx packages/web/e2e/bench-drag.ts   (prints JSON; target ≤ 4 ms per frame)
import sharp from 'sharp';
import { writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { resolve } from 'node:path';
import { dataDir, launchBrowser, openEditor, startServer, waitReady } from './harness.ts';

type Hone = {
  ready: boolean; picture: { name: string } | null;
  rig: { vertices: number; triangles: number; joints: number; width: number; height: number } | null;
  deformationMesh: { vertices: number; triangles: number } | null;
  hierarchy: { jointParent: number[] } | null;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  pick(x: number, y: number): { pivotJoint: number } | null;
  toClient(x: number, y: number): { x: number; y: number };
  frameTimes(): number[]; resetFrameTimes(): void; setLayer(name: string, on: boolean): void;
  setDeformMode(mode: 'jointed' | 'smooth' | 'rigid'): void;
};
declare const window: Window & { __hone: Hone };

const size = 2048;
const file = resolve(tmpdir(), `hone-bench-${size}.png`);
writeFileSync(file, await sharp(resolve(dataDir, 'animated-drawings/characters/char1/texture.png'))
  .resize(size, size, { fit: 'fill' }).png().toBuffer());

const { server } = await startServer();
const browser = await launchBrowser();
const errors: string[] = [];
try {
  const t0 = Date.now();
  const page = await openEditor(browser, server.resolvedUrls!.local[0], errors);
  await waitReady(page, 60_000);
  const t1 = Date.now();
  await page.setInputFiles('#file', file);
  await page.waitForFunction(() => window.__hone.picture?.name.startsWith('hone-bench') && window.__hone.ready, undefined, { timeout: 60_000 });
  const loadMs = { sample: t1 - t0, bench: Date.now() - t1 };
  const rig = await page.evaluate(() => ({ ...window.__hone.rig, deformation: window.__hone.deformationMesh }));
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const results: Record<string, unknown>[] = [];
  for (const mode of ['jointed', 'smooth'] as const) {
    await page.evaluate((m) => window.__hone.setDeformMode(m), mode);
    for (const layers of [['contour', 'skeleton'], ['contour', 'triangles', 'axis', 'skeleton']]) {
      await page.evaluate((on) => ['contour', 'triangles', 'axis', 'skeleton'].forEach((l) => window.__hone.setLayer(l, on.includes(l))), layers);
      results.push({ mode: `fk-${mode}`, layers, ...(await drag(page, cdp)) });
    }
  }
  await page.evaluate(() => window.__hone.setDeformMode('jointed'));
  await page.evaluate(() => ['contour', 'triangles', 'axis', 'skeleton'].forEach((l) => window.__hone.setLayer(l, ['contour', 'skeleton'].includes(l))));
  results.push({ mode: 'fk-jointed-into-body', layers: ['contour', 'skeleton'], ...(await dragIntoBody(page, cdp)) });
  results.push({ mode: 'ik', layers: ['contour', 'skeleton'], ...(await dragIK(page, cdp)) });
  results.push({ mode: 'arap', layers: ['contour', 'skeleton'], ...(await dragArap(page, cdp)) });
  console.log(JSON.stringify({ picture: `${size}x${size}`, mesh: rig, targetMs: 4, loadMs, results, consoleErrors: errors }, null, 2));
} finally {
  await browser.close();
  await server.close();
}

type Page = import('playwright-core').Page;
type Cdp = import('playwright-core').CDPSession;

/** The left hand (leftmost end joint below a joint below the root) and a far end, in image pixels. */
async function hands(page: Page) {
  return page.evaluate(() => {
    const h = window.__hone;
    const sk = h.skeleton()!;
    const parent = h.hierarchy!.jointParent;
    const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0 && parent[j.i] >= 0 && parent[parent[j.i]] >= 0).sort((a, b) => a.x - b.x);
    return { hand: ends[0], base: sk.joints[parent[parent[ends[0].i]]], other: ends.slice(1).map((j) => ({ x: j.x, y: j.y })) };
  });
}

/** Presses at client `from`, moves through client `path` (a frame every other move), releases; frame statistics. */
async function timedPath(page: Page, cdp: Cdp, from: { x: number; y: number }, path: { x: number; y: number }[]) {
  await page.mouse.move(from.x, from.y);
  await page.evaluate(() => new Promise(requestAnimationFrame));
  await page.evaluate(() => window.__hone.resetFrameTimes());
  await page.mouse.down();
  await page.evaluate(() => new Promise(requestAnimationFrame));
  const pressMs = (await page.evaluate(() => window.__hone.frameTimes())).reduce((a, b) => a + b, 0);
  await page.evaluate(() => window.__hone.resetFrameTimes());
  const metric = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'ScriptDuration')!.value * 1000;
  const script0 = await metric();
  for (let k = 0; k < path.length; k++) {
    await page.mouse.move(path[k].x, path[k].y);
    if (k % 2 === 1) await page.evaluate(() => new Promise(requestAnimationFrame));
  }
  const script1 = await metric();
  const frames = await page.evaluate(() => window.__hone.frameTimes());
  await page.mouse.up();
  return { pressMs: round(pressMs), ...stats(frames, script1 - script0) };
}

/**
 * FK, the jointed default: the right upper arm turned from rest to 90° clockwise, down across the body, where ARAP's
 * seam folds and the untangling works hardest (`smoothOutFolds`), in 120 moves.
 */
async function dragIntoBody(page: Page, cdp: Cdp) {
  await page.keyboard.press('v');
  const { at, pivot } = await page.evaluate(() => {
    const h = window.__hone;
    const sk = h.skeleton()!;
    const parent = h.hierarchy!.jointParent;
    const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0 && parent[j.i] >= 0 && parent[parent[j.i]] >= 0).sort((a, b) => b.x - a.x);
    const elbow = sk.joints[parent[ends[0].i]];
    const base = sk.joints[parent[parent[ends[0].i]]];
    const at = { x: base.x + 0.7 * (elbow.x - base.x), y: base.y + 0.7 * (elbow.y - base.y) };
    const part = h.pick(at.x, at.y)!;
    return { at: h.toClient(at.x, at.y), pivot: h.toClient(sk.joints[part.pivotJoint].x, sk.joints[part.pivotJoint].y) };
  });
  const r = Math.hypot(at.x - pivot.x, at.y - pivot.y);
  const a0 = Math.atan2(at.y - pivot.y, at.x - pivot.x);
  const path = Array.from({ length: 120 }, (_, k) => {
    const a = a0 + (Math.PI / 2) * ((k + 1) / 120);
    return { x: pivot.x + r * Math.cos(a), y: pivot.y + r * Math.sin(a) };
  });
  const result = await timedPath(page, cdp, at, path);
  const edits = await page.evaluate(() => (window as unknown as { __hone: { pose: { type: string }[] } }).__hone.pose.map((p) => p.type));
  if (edits.join() !== 'rotate') throw new Error(`the drag should have committed one rotation, got ${edits}`);
  await page.keyboard.press('Control+z');
  return result;
}

/** IK: the left hand dragged round a circle inside its reach. */
async function dragIK(page: Page, cdp: Cdp) {
  await page.keyboard.press('i');
  const { hand, base } = await hands(page);
  const from = await page.evaluate((p) => window.__hone.toClient(p.x, p.y), hand);
  const centre = await page.evaluate((p) => window.__hone.toClient(p.x, p.y), base);
  const r = 0.75 * Math.hypot(from.x - centre.x, from.y - centre.y);
  const a0 = Math.atan2(from.y - centre.y, from.x - centre.x);
  const path = Array.from({ length: 120 }, (_, k) => ({ x: centre.x + r * Math.cos(a0 + Math.sin((k / 120) * Math.PI) * 0.8), y: centre.y + r * Math.sin(a0 + Math.sin((k / 120) * Math.PI) * 0.8) }));
  const result = await timedPath(page, cdp, from, path);
  const edits = await page.evaluate(() => (window as unknown as { __hone: { pose: { type: string }[] } }).__hone.pose.map((p) => p.type));
  if (edits.join() !== 'ik') throw new Error(`the IK drag should have committed one IK edit, got ${edits}`);
  await page.keyboard.press('Control+z');
  return result;
}

/** ARAP: pins on the other limb ends, the left hand pulled about; `pressMs` includes the factorisation. */
async function dragArap(page: Page, cdp: Cdp) {
  await page.keyboard.press('a');
  const { hand, other } = await hands(page);
  for (const p of other) {
    const c = await page.evaluate((q) => window.__hone.toClient(q.x, q.y), p);
    await page.mouse.click(c.x, c.y);
  }
  const from = await page.evaluate((p) => window.__hone.toClient(p.x, p.y), hand);
  const path = Array.from({ length: 120 }, (_, k) => ({ x: from.x + 40 * Math.sin((k / 120) * 2 * Math.PI), y: from.y - 60 * Math.sin((k / 120) * Math.PI) }));
  const result = await timedPath(page, cdp, from, path);
  const edits = await page.evaluate(() => (window as unknown as { __hone: { pose: { type: string }[] } }).__hone.pose.map((p) => p.type));
  if (edits.join() !== 'arap') throw new Error(`the ARAP drag should have committed one ARAP edit, got ${edits}`);
  await page.keyboard.press('Control+z');
  await page.keyboard.press('v');
  return { pins: other.length, ...result };
}

function stats(frames: number[], scriptMs: number) {
  frames.sort((a, b) => a - b);
  const q = (p: number) => frames[Math.min(frames.length - 1, Math.floor(p * frames.length))];
  return { frames: frames.length, medianMs: round(q(0.5)), p95Ms: round(q(0.95)), maxMs: round(frames[frames.length - 1]), cdpScriptMsPerFrame: round(scriptMs / frames.length) };
}

async function drag(page: import('playwright-core').Page, cdp: import('playwright-core').CDPSession) {
  const { at, pivot } = await page.evaluate(() => {
    const h = window.__hone;
    const sk = h.skeleton()!;
    const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0).sort((a, b) => a.x - b.x);
    const tip = ends[0];
    const k = sk.bones.indexOf(tip.i);
    const other = sk.joints[sk.bones[k % 2 === 0 ? k + 1 : k - 1]];
    const at = { x: tip.x + 0.3 * (other.x - tip.x), y: tip.y + 0.3 * (other.y - tip.y) };
    const part = h.pick(at.x, at.y)!;
    return { at: h.toClient(at.x, at.y), pivot: h.toClient(sk.joints[part.pivotJoint].x, sk.joints[part.pivotJoint].y) };
  });
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  await page.evaluate(() => window.__hone.resetFrameTimes());
  const metric = async () => {
    const { metrics } = await cdp.send('Performance.getMetrics');
    return metrics.find((m) => m.name === 'ScriptDuration')!.value * 1000;
  };
  const script0 = await metric();
  const r = Math.hypot(at.x - pivot.x, at.y - pivot.y);
  const a0 = Math.atan2(at.y - pivot.y, at.x - pivot.x);
  const steps = 120;
  for (let k = 1; k <= steps; k++) {
    const a = a0 + Math.sin((k / steps) * 1.25 * Math.PI) * 0.9;
    await page.mouse.move(pivot.x + r * Math.cos(a), pivot.y + r * Math.sin(a));
    if (k % 2 === 0) await page.evaluate(() => new Promise(requestAnimationFrame));
  }
  const script1 = await metric();
  const frames = await page.evaluate(() => window.__hone.frameTimes());
  await page.mouse.up();
  const pose = await page.evaluate(() => (window as unknown as { __hone: { pose: { angleDeg: number }[] } }).__hone.pose.length);
  if (pose !== 1) throw new Error(`the drag should have committed one rotation, the pose has ${pose}`);
  await page.keyboard.press('Control+z');
  frames.sort((a, b) => a - b);
  const q = (p: number) => frames[Math.min(frames.length - 1, Math.floor(p * frames.length))];
  return {
    frames: frames.length,
    medianMs: round(q(0.5)),
    p95Ms: round(q(0.95)),
    maxMs: round(frames[frames.length - 1]),
    // The page's whole script time (CDP ScriptDuration, includes event dispatch and our test hooks) per frame.
    cdpScriptMsPerFrame: round((script1 - script0) / frames.length),
  };
}

function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}
