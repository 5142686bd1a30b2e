// Deformation in the editor, in Debian's Chromium: FK over the bone hierarchy (the default jointed skin), IK, ARAP.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { dataDir, editorSession, screenshotsDir } from './harness.ts';
import { boxDifference, pixel, shoot } from './pixels.ts';
import { pageSteps, type P } from './pageSteps.ts';

type Hone = {
  state: string; tool: string;
  pose: { type: string; angleDeg?: number; endJoint?: number; pivotJoint?: number }[];
  pins: number[];
  hierarchy: { root: number; jointParent: number[]; jointBone: number[] } | null;
  skeleton(): { joints: { x: number; y: number; kind: number }[]; bones: number[] } | null;
  toClient(x: number, y: number): P;
  pick(x: number, y: number): { bone: number; pivotJoint: number; tipJoint: number } | null;
  deformed(ids?: number[]): P[] | null;
  nearestVertex(x: number, y: number): number;
  foldedTriangles(): number | null;
  setLayer(name: string, on: boolean): void;
  deformMode: string;
};
declare const window: Window & { __hone: Hone };

const screenshots = screenshotsDir;
let page: Page;
const errors: string[] = [];
const hone = <K extends keyof Hone>(key: K) => page.evaluate((k) => JSON.parse(JSON.stringify(window.__hone[k as keyof Hone] ?? null)), key) as Promise<Hone[K]>;
const { toClient, skeleton, layers, frame, dragTo, turn, openPng } = pageSteps(() => page);
const dist = (a: P, b: P) => Math.hypot(a.x - b.x, a.y - b.y);

/** The two-bone limb (base → elbow → hand) whose hand is farthest left or right: the sample's arms. */
async function arm(side: 'left' | 'right') {
  const h = (await hone('hierarchy'))!;
  const sk = await skeleton();
  const hands = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0 && h.jointParent[j.i] >= 0 && h.jointParent[h.jointParent[j.i]] >= 0);
  hands.sort((a, b) => (side === 'left' ? a.x - b.x : b.x - a.x));
  const hand = hands[0].i;
  const elbow = h.jointParent[hand];
  const base = h.jointParent[elbow];
  // The far end for "pixels that must not move": the end joint farthest from the hand.
  const ends = sk.joints.map((j, i) => ({ ...j, i })).filter((j) => j.kind === 0);
  const far = ends.reduce((b, j) => (dist(j, sk.joints[hand]) > dist(b, sk.joints[hand]) ? j : b));
  return { hand, elbow, base, far, joints: sk.joints };
}

async function away() {
  await page.mouse.move(5, 845);
  await frame();
}

async function shotWithout() {
  await away();
  await layers([]);
  await frame();
  return shoot(page);
}

const session = editorSession(errors);
beforeAll(async () => {
  page = await session.start();
});
afterAll(() => session.stop());

describe('deformation', () => {
  it('FK: turning the upper arm carries the forearm and the hand, and the picture\'s hand follows its bone (the jointed default)', async () => {
    expect(await hone('deformMode')).toBe('jointed');
    const { hand, elbow, base, far, joints } = await arm('right');
    const handVertex = await page.evaluate((q) => window.__hone.nearestVertex(q.x, q.y), joints[hand]);
    const [handRest] = (await page.evaluate((id) => window.__hone.deformed([id]), handVertex))!;
    const before = await shotWithout();
    // A press on the upper arm nearer the elbow: the pivot (the farther end) is the shoulder side.
    const at = { x: joints[base].x + 0.65 * (joints[elbow].x - joints[base].x), y: joints[base].y + 0.65 * (joints[elbow].y - joints[base].y) };
    const picked = (await page.evaluate((q) => window.__hone.pick(q.x, q.y), at))!;
    expect(picked.pivotJoint).toBe(base);
    expect(picked.tipJoint).toBe(elbow);
    const c = await toClient(at);
    const pv = await toClient(joints[base]);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    const r = dist(c, pv);
    const a0 = Math.atan2(c.y - pv.y, c.x - pv.x);
    for (let k = 1; k <= 12; k++) {
      const a = a0 - ((35 * Math.PI) / 180) * (k / 12);
      await page.mouse.move(pv.x + r * Math.cos(a), pv.y + r * Math.sin(a));
    }
    await page.mouse.up();
    const pose = await hone('pose');
    expect(pose).toHaveLength(1);
    expect(pose[0].angleDeg).toBeCloseTo(-35, 0);
    const now = (await skeleton()).joints;
    // The hand went round the shoulder by the same angle, at the same distance: carried by the upper arm.
    const turn = (j: number) => Math.atan2(now[j].y - now[base].y, now[j].x - now[base].x) - Math.atan2(joints[j].y - joints[base].y, joints[j].x - joints[base].x);
    expect((((turn(hand) * 180) / Math.PI + 540) % 360) - 180).toBeCloseTo(-35, 0);
    expect(dist(now[hand], now[base])).toBeCloseTo(dist(joints[hand], joints[base]), 1);
    // The mesh at the hand went round the shoulder with it, to within 3 px of where the bone takes it (it lies in the
    // seam bands' ARAP solve, not in a pinned core; the smooth skin leaves it some 80 px behind on char1).
    const [handNow] = (await page.evaluate((id) => window.__hone.deformed([id]), handVertex))!;
    const [c35, s35] = [Math.cos((-35 * Math.PI) / 180), Math.sin((-35 * Math.PI) / 180)];
    const carried = { x: now[base].x + c35 * (handRest.x - joints[base].x) - s35 * (handRest.y - joints[base].y), y: now[base].y + s35 * (handRest.x - joints[base].x) + c35 * (handRest.y - joints[base].y) };
    expect(dist(handNow, carried)).toBeLessThan(3);
    const after = await shotWithout();
    const handC = await toClient(joints[hand]);
    const farC = await toClient(far);
    // The end joint sits at the hand's centre, which in a line drawing is paper-coloured: compare a box that takes in its outline.
    expect(boxDifference(before, after, handC.x, handC.y, 24)).toBeGreaterThan(8);
    expect(boxDifference(before, after, farC.x, farC.y, 10)).toBeLessThan(1);
    await layers(['contour', 'skeleton']);
    await away();
    writeFileSync(resolve(screenshots, 'fk-drag.png'), (await shoot(page)).png);
    await page.keyboard.press('r');
    expect(errors).toEqual([]);
  });

  it('FK: no triangle folds when either upper arm or forearm is turned 90° either way (the jointed default)', async () => {
    // Counterexample met: with the local untangling alone (before smoothOutFolds), the upper arms' turns folded 2, 2,
    // 11 and 6 triangles (left +90°, left −90°, right +90°, right −90°).
    const counts: string[] = [];
    let folded = 0;
    for (const side of ['left', 'right'] as const) {
      const { hand, elbow, base, joints } = await arm(side);
      for (const [from, to] of [[base, elbow], [elbow, hand]]) {
        for (const degrees of [90, -90]) {
          await turn({ x: joints[from].x + 0.7 * (joints[to].x - joints[from].x), y: joints[from].y + 0.7 * (joints[to].y - joints[from].y) }, degrees);
          expect(Math.abs((await hone('pose'))[0].angleDeg!)).toBeGreaterThan(80);
          const n = (await page.evaluate(() => window.__hone.foldedTriangles()))!;
          counts.push(`${side} ${from}→${to} ${degrees}°: ${n}`);
          folded += n;
          if (side === 'right' && from === base && degrees === 90) {
            await layers([]);
            await away();
            writeFileSync(resolve(screenshots, 'fk-arm-into-body.png'), (await shoot(page)).png);
            await layers(['contour', 'skeleton']);
          }
          await page.keyboard.press('Control+z');
          expect(await hone('pose')).toHaveLength(0);
        }
      }
    }
    console.log(`sample's arms turned ±90°, folded triangles: ${counts.join(', ')}`);
    expect(folded).toBe(0);
    expect(errors).toEqual([]);
  });

  it('IK: dragging a hand bends the elbow and the hand reaches the target', async () => {
    await page.keyboard.press('i');
    expect(await hone('tool')).toBe('ik');
    const { hand, elbow, base, far, joints } = await arm('left');
    const before = await shotWithout();
    // A reachable target: the hand brought in towards the shoulder and turned up a little.
    const dx = joints[hand].x - joints[base].x;
    const dy = joints[hand].y - joints[base].y;
    const t = 0.7, turn = (25 * Math.PI) / 180;
    const target = { x: joints[base].x + t * (Math.cos(turn) * dx - Math.sin(turn) * dy), y: joints[base].y + t * (Math.sin(turn) * dx + Math.cos(turn) * dy) };
    await dragTo(joints[hand], target);
    const pose = await hone('pose');
    expect(pose.map((p) => p.type)).toEqual(['ik']);
    expect(pose[0].endJoint).toBe(hand);
    const now = (await skeleton()).joints;
    expect(dist(now[hand], target)).toBeLessThan(3);
    expect(dist(now[elbow], joints[elbow])).toBeGreaterThan(5); // the elbow bent
    expect(dist(now[base], joints[base])).toBeLessThan(1e-6); // the chain stops at the branch point
    const after = await shotWithout();
    const handC = await toClient(joints[hand]);
    const farC = await toClient(far);
    // The end joint sits at the hand's centre, which in a line drawing is paper-coloured: compare a box that takes in its outline.
    expect(boxDifference(before, after, handC.x, handC.y, 24)).toBeGreaterThan(8);
    expect(boxDifference(before, after, farC.x, farC.y, 10)).toBeLessThan(1);
    await layers(['contour', 'skeleton']);
    await page.mouse.move(...Object.values(await toClient(now[hand])) as [number, number]);
    await frame();
    writeFileSync(resolve(screenshots, 'ik-drag.png'), (await shoot(page)).png);
    await page.keyboard.press('Control+z');
    expect(await hone('pose')).toHaveLength(0);
    expect(errors).toEqual([]);
  });

  it('ARAP: pins hold, the dragged point moves', async () => {
    await page.keyboard.press('a');
    expect(await hone('tool')).toBe('arap');
    const { hand, far, joints } = await arm('right');
    const sk = await skeleton();
    // Pins on the other end joints (head and feet): click each.
    const pinAt = sk.joints.filter((j, i) => j.kind === 0 && i !== hand).filter((j) => dist(j, joints[hand]) > 150);
    for (const p of pinAt) {
      const c = await toClient(p);
      await page.mouse.click(c.x, c.y);
    }
    const pins = await hone('pins');
    expect(pins).toHaveLength(pinAt.length);
    const pinned0 = (await page.evaluate((ids) => window.__hone.deformed(ids), pins))!;
    const before = await shotWithout();
    const from = joints[hand];
    const handle = await page.evaluate((q) => window.__hone.nearestVertex(q.x, q.y), from);
    const start = (await page.evaluate((ids) => window.__hone.deformed(ids), [handle]))![0];
    const to = { x: from.x - 40, y: from.y - 60 };
    await dragTo(from, to);
    const pose = await hone('pose');
    expect(pose.map((p) => p.type)).toEqual(['arap']);
    const moved = (await page.evaluate((ids) => window.__hone.deformed(ids), [handle]))![0];
    expect(dist(moved, { x: start.x - 40, y: start.y - 60 })).toBeLessThan(1);
    const pinned1 = (await page.evaluate((ids) => window.__hone.deformed(ids), pins))!;
    for (let i = 0; i < pins.length; i++) expect(dist(pinned0[i], pinned1[i])).toBeLessThan(1e-6);
    const after = await shotWithout();
    for (const p of pinned0) {
      const c = await toClient(p);
      expect(boxDifference(before, after, c.x, c.y, 6)).toBeLessThan(2); // pixels at a pin did not move
    }
    // The hand's outline left its place (a box around the hand: its inside is paper-coloured before and after).
    const handC = await toClient(from);
    expect(boxDifference(before, after, handC.x, handC.y, 30)).toBeGreaterThan(4);
    const farC = await toClient(far);
    expect(boxDifference(before, after, farC.x, farC.y, 10)).toBeLessThan(2);
    await layers(['contour', 'skeleton']);
    await away();
    writeFileSync(resolve(screenshots, 'arap-drag.png'), (await shoot(page)).png);
    await page.keyboard.press('Control+z');
    expect(await hone('pose')).toHaveLength(0);
    await page.keyboard.press('v');
    expect(errors).toEqual([]);
  });

  it('a part turned across another is painted over it, as the export paints it: the most moved on top', async () => {
    // char3's left leg (the bone from the branch point in its body to the knee) turned 90° clockwise lies across
    // the body and the left arm. Painted in mesh order (as the editor did), 9 of the 49 ink vertices of the leg that moved showed their ink
    // there; painted most-moved on top (`paintOrder`, as `renderFrame` exports it), 48.
    await openPng('char3.png', readFileSync(resolve(dataDir, 'animated-drawings/characters/char3/texture.png')));
    const sk = await skeleton();
    const nearest = (x: number, y: number) => sk.joints.reduce((b, j, i) => (dist(j, { x, y }) < dist(sk.joints[b], { x, y }) ? i : b), 0);
    const [hip, knee] = [sk.joints[nearest(293, 258)], sk.joints[nearest(188, 335)]];
    expect(dist(hip, { x: 293, y: 258 }) + dist(knee, { x: 188, y: 335 })).toBeLessThan(4);
    const rest = (await page.evaluate(() => window.__hone.deformed()))!;
    const restShot = await shotWithout();
    await turn({ x: hip.x + 0.7 * (knee.x - hip.x), y: hip.y + 0.7 * (knee.y - hip.y) }, 90);
    expect((await hone('pose'))[0].angleDeg).toBeCloseTo(90, 0);
    const posed = (await page.evaluate(() => window.__hone.deformed()))!;
    const posedShot = await shotWithout();
    const [o, u] = [await toClient({ x: 0, y: 0 }), await toClient({ x: 100, y: 0 })];
    const client = (p: P) => ({ x: o.x + ((u.x - o.x) / 100) * p.x, y: o.y + ((u.x - o.x) / 100) * p.y });
    const luma = (shot: Awaited<ReturnType<typeof shoot>>, p: P) => {
      const [r, g, b] = pixel(shot, client(p).x, client(p).y);
      return 0.299 * r + 0.587 * g + 0.114 * b;
    };
    // The leg's vertices on ink (its outline) that moved far: their ink must show where they went.
    const ink = rest.map((_, v) => v).filter((v) => dist(rest[v], posed[v]) > 30 && luma(restShot, rest[v]) < 90);
    const shown = ink.filter((v) => luma(posedShot, posed[v]) < 110);
    console.log(`char3's leg turned 90°: ${shown.length} of ${ink.length} ink vertices show ink`);
    expect(ink.length).toBeGreaterThan(30);
    expect(shown.length / ink.length).toBeGreaterThan(0.9);
    expect(errors).toEqual([]);
  });
});
