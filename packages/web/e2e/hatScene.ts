// The pieces scene of the end-to-end files: an orange figure, a blue hat floating above its head and (optionally)
// a dark speck of dust, painted at twice the size of core's test figure so the screenshots read well.
import sharp from 'sharp';
import type { Page } from 'playwright-core';
import type { P, pageSteps } from './pageSteps.ts';

type Capsule = [number, number, number, number, number];
/** The scale of the painting over the test figure's coordinates. */
export const S = 2;
const body: Capsule[] = [
  [120, 90, 120, 200, 22], [120, 70, 120, 70, 26], [120, 130, 60, 180, 9], [120, 130, 180, 180, 9],
  [120, 200, 95, 285, 10], [120, 200, 145, 285, 10],
];
const hat: Capsule = [95, 28, 145, 28, 10];
/** The speck, [x1, y1, x2, y2, radius] in the test figure's coordinates. */
export const speck: Capsule = [20, 20, 20, 20, 2];
/** On the head, on the hat's right end, and inside the hat off its bone and joints (image pixels of the painting). */
export const HEAD: P = { x: 120 * S, y: 62 * S };
export const HAT_END: P = { x: 138 * S, y: 28 * S };
export const HAT_LEFT: P = { x: 108 * S, y: 22 * S };

/** The painting (white paper), as a PNG. */
export function hatPng(withSpeck: boolean): Promise<Buffer> {
  const width = 240 * S, height = 300 * S;
  const data = new Uint8Array(width * height * 4).fill(255);
  const inside = ([x1, y1, x2, y2, r]: Capsule, x: number, y: number) => {
    const dx = x2 - x1, dy = y2 - y1, ll = dx * dx + dy * dy;
    const s = ll > 0 ? Math.max(0, Math.min(1, ((x - x1) * dx + (y - y1) * dy) / ll)) : 0;
    return Math.hypot(x - x1 - s * dx, y - y1 - s * dy) <= r;
  };
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const u = (x + 0.5) / S - 0.5, v = (y + 0.5) / S - 0.5;
      const colour = body.some((c) => inside(c, u, v)) ? [230, 120, 40] : inside(hat, u, v) ? [40, 80, 200] : withSpeck && inside(speck, u, v) ? [60, 60, 60] : null;
      if (colour) data.set(colour, 4 * (y * width + x));
    }
  }
  return sharp(Buffer.from(data), { raw: { width, height, channels: 4 } }).png().toBuffer();
}

/** Blue hat paint, not orange figure or white paper. */
export const blue = ([r, g, b]: [number, number, number]) => b > 150 && r < 120;

/** Where `p` goes when turned by `angleDeg` (clockwise on screen) about `pivot`. */
export function turnedAbout(pivot: P, angleDeg: number, p: P): P {
  const a = (angleDeg * Math.PI) / 180;
  return { x: pivot.x + Math.cos(a) * (p.x - pivot.x) - Math.sin(a) * (p.y - pivot.y), y: pivot.y + Math.sin(a) * (p.x - pivot.x) + Math.cos(a) * (p.y - pivot.y) };
}

/** Hangs the hat on the head bone as a user does: hover the hat, "Attach to bone", click the head. */
export async function attachHatToHead(page: Page, steps: Pick<ReturnType<typeof pageSteps>, 'hover' | 'frame'>): Promise<void> {
  await steps.hover(HAT_END);
  await page.click('#attach-piece');
  await steps.hover(HEAD);
  await page.mouse.down();
  await page.mouse.up();
  await steps.frame();
}
