// Bench: script time per frame while dragging a limb, in Chromium, on a 2048×2048 picture with its mesh.
// Run: npx tsx packages/web/e2e/bench-drag.ts   (prints JSON; target ≤ 4 ms per frame)
import sharp from 'sharp';
import { writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { resolve } from 'node:path';
import { dataDir, launchBrowser, openEditor, startServer, waitReady } from './harness.ts';

type Hone = {
  ready: boolean; picture: { name: string } | null;
  rig: { vertices: number; triangles: number; joints: number; width: number; height: number } | null;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  pick(x: number, y: number): { pivotJoint: number } | null;
  toClient(x: number, y: number): { x: number; y: number };
  frameTimes(): number[]; resetFrameTimes(): void; setLayer(name: string, on: boolean): void;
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
  const rig = await page.evaluate(() => window.__hone.rig);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const results: Record<string, unknown>[] = [];
  for (const layers of [['contour', 'skeleton'], ['contour', 'triangles', 'axis', 'skeleton']]) {
    await page.evaluate((on) => ['contour', 'triangles', 'axis', 'skeleton'].forEach((l) => window.__hone.setLayer(l, on.includes(l))), layers);
    results.push({ layers, ...(await drag(page, cdp)) });
  }
  console.log(JSON.stringify({ picture: `${size}x${size}`, mesh: rig, targetMs: 4, loadMs, results, consoleErrors: errors }, null, 2));
} finally {
  await browser.close();
  await server.close();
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
