// Named after a bug: a drawing photographed with the table showing round the page. The adaptive threshold read
// the step from the page to the table as a line of ink all along the page's edge, and filling the outline filled
// the page: char1 on a brown table gave "the whole picture is foreground" (ink method) or a mask of the page
// (auto, IoU 0.50; 0.24–0.33 on char2–4); a white margin did the same. `findPaper` finds the page first.
// Measured now: brown table and white margin give the photo's own IoU (0.961–0.985); the page turned 7° on the
// table 0.967 / 0.960 / 0.965 / 0.952.
// Two more bugs of the same family. The page turned 2° in a white margin 4 px wide (what straightening a photo
// leaves): the margin covered 3–5 % of the picture, under the 5 % `findPaper` asked of a backdrop, and the page's
// edge read as ink (char1–3: IoU 0.28–0.50); with the page found, char4's legs, which reach the page's darker bottom
// edge, were joined along it (0.75), because the paper beyond the page's edge was set to blank paper, a step against
// that edge; now the paper's brightness is estimated on the page alone (`adaptiveThreshold`'s region). The page
// turned 7° with transparent corners: the alpha method took the whole page (0.28–0.50), and so did the ink method;
// the opaque part is now looked at as a page. Both now give the photo's own IoU (0.963–0.985).
import { beforeAll, describe, expect, it } from 'vitest';
import sharp from 'sharp';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind } from '../../src/types.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import { findPaper } from '../../src/mask/findPaper.ts';
import { darkestChannel } from '../../src/mask/inkForeground.ts';
import type { Picture } from '../../src/types.ts';
import { drawingNames, drawingPath, loadPicture } from '../helpers/loadPicture.ts';
import { alphaReference, iou as maskIou } from './helpers.ts';

/** The picture turned by `degrees` about its centre and laid on a table `margin` px wider each side (nearest pixel). */
function onTable(picture: Picture, margin: number, degrees: number, table: (x: number, y: number) => readonly number[]): Picture {
  const width = picture.width + 2 * margin;
  const height = picture.height + 2 * margin;
  const data = new Uint8Array(4 * width * height);
  const [cos, sin] = [Math.cos((degrees * Math.PI) / 180), Math.sin((degrees * Math.PI) / 180)];
  const [cx, cy] = [(picture.width - 1) / 2, (picture.height - 1) / 2];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      // The source pixel: undo the turn about the page's centre.
      const [dx, dy] = [x - margin - cx, y - margin - cy];
      const sx = Math.round(cx + cos * dx + sin * dy);
      const sy = Math.round(cy - sin * dx + cos * dy);
      const o = 4 * (y * width + x);
      if (sx >= 0 && sy >= 0 && sx < picture.width && sy < picture.height) data.set(picture.data.subarray(4 * (sy * picture.width + sx), 4 * (sy * picture.width + sx) + 4), o);
      else {
        const colour = table(x, y);
        data.set([colour[0], colour[1], colour[2], colour[3] ?? 255], o);
      }
    }
  }
  return { width, height, data };
}

/** A wooden table: brown with a deterministic grain of ±12 levels. */
const wood = (x: number, y: number) => {
  const grain = Math.round(12 * Math.sin(x * 0.31 + Math.sin(y * 0.05) * 3));
  return [96 + grain, 64 + grain, 40 + grain];
};
const white = () => [255, 255, 255];
/** No table: the corners of a page turned to straighten it, saved with transparency. */
const clear = () => [0, 0, 0, 0];

/** IoU of the mask against the hand-made one laid the same way (its R channel > 127). */
function iou(found: Uint8Array, truth: Picture): number {
  let both = 0;
  let either = 0;
  for (let i = 0; i < found.length; i++) {
    const t = truth.data[4 * i] > 127 ? 1 : 0;
    both += found[i] & t;
    either += found[i] | t;
  }
  return both / either;
}

describe('a page photographed on a table', () => {
  const scenes = [
    ['brown table', 40, 0, wood],
    ['white margin', 40, 0, white],
    ['brown table, page turned 7°', 60, 7, wood],
    ['white margin, page turned 2°', 4, 2, white],
    ['transparent corners, page turned 7°', 40, 7, clear],
  ] as const;
  const plain = new Map<string, number>();
  const pictures = new Map<string, [Picture, Picture]>();
  beforeAll(async () => {
    for (const name of drawingNames) {
      const [texture, truth] = [await loadPicture(drawingPath(name, 'texture.png')), await loadPicture(drawingPath(name, 'mask.png'))];
      pictures.set(name, [texture, truth]);
      plain.set(name, iou(computeMask(texture).mask.data, truth));
    }
  });

  it('finds no page in the photos where the paper fills the frame (their masks are unchanged)', () => {
    for (const name of drawingNames) {
      const [texture] = pictures.get(name)!;
      expect(findPaper(texture, darkestChannel(texture)), name).toBeNull();
    }
  });

  for (const [scene, margin, degrees, table] of scenes) {
    it(`${scene}: the mask is the drawing's, not the page's (IoU within 0.04 of the photo without the table)`, () => {
      const figures: string[] = [];
      for (const name of drawingNames) {
        const [texture, truth] = pictures.get(name)!;
        const photo = onTable(texture, margin, degrees, table);
        // The hand-made mask laid the same way, on black.
        const laid = onTable(truth, margin, degrees, () => [0, 0, 0]);
        for (const method of ['auto', 'ink'] as const) {
          const score = iou(computeMask(photo, { method }).mask.data, laid);
          figures.push(`${name} ${method} ${score.toFixed(3)}`);
          expect(score, `${name} ${method}`).toBeGreaterThanOrEqual(plain.get(name)! - 0.04);
        }
      }
      console.log(`${scene}: ${figures.join(', ')}`);
    });
  }
});

// Two bugs met turning the photos by sharp (which blends the turned edge with the colour laid round it). Turned 25–60°
// with transparent corners, the opaque page filled under 60 % of its upright box, so it was never looked at as a page
// and the whole page came out (2 ends); now its box along the diagonals counts too (`isBoxy`). Turned so on black or
// brown, the page was found but its blended edge read as ink all round it, in a digital margin left unshrunk (IoU
// 0.28–0.50, 2 ends); now the page is shrunk by a pixel there when it is turned.
describe('a page turned by an image editor (blended edge), on transparency, black and a brown backdrop', () => {
  it('gives the drawing\'s mask (IoU within 0.04 of the photo upright) and, at 45°, the same count of end joints', async () => {
    const figures: string[] = [];
    for (const name of drawingNames) {
      const path = drawingPath(name, 'texture.png');
      const upright = await loadPicture(path);
      const truthUpright = await loadPicture(drawingPath(name, 'mask.png'));
      const plain = iou(computeMask(upright).mask.data, truthUpright);
      const ends = (picture: Picture) => Array.from(buildRig(picture).skeleton.jointKinds).filter((k) => k === JointKind.end).length;
      const uprightEnds = ends(upright);
      for (const degrees of [30, 45]) {
        const truth = await turned(drawingPath(name, 'mask.png'), degrees, { r: 0, g: 0, b: 0, alpha: 1 });
        for (const [backdrop, colour] of [['clear', { r: 0, g: 0, b: 0, alpha: 0 }], ['black', { r: 0, g: 0, b: 0, alpha: 1 }], ['brown', { r: 120, g: 90, b: 60, alpha: 1 }]] as const) {
          const photo = await turned(path, degrees, colour);
          const score = iou(computeMask(photo).mask.data, truth);
          figures.push(`${name} ${degrees}° ${backdrop} ${score.toFixed(3)}`);
          expect(score, `${name} ${degrees}° on ${backdrop}`).toBeGreaterThanOrEqual(plain - 0.04);
          if (degrees === 45 && backdrop === 'black') expect(ends(photo), `${name} 45° on black: end joints`).toBe(uprightEnds);
        }
      }
    }
    console.log(`pages turned by sharp: ${figures.join(', ')}`);
  });
});

/** The picture at `path` turned by `degrees` (clockwise) by sharp, its canvas grown to hold it and filled with `background`. */
async function turned(path: string, degrees: number, background: { r: number; g: number; b: number; alpha: number }): Promise<Picture> {
  const { data, info } = await sharp(path).ensureAlpha().rotate(degrees, { background }).raw().toBuffer({ resolveWithObject: true });
  return { width: info.width, height: info.height, data: new Uint8Array(data) };
}

// Bug: a photo on a canvas widened with a picked colour (here its top-left pixel's, near the paper's): the margin's
// colour was taken for the background with the tolerance of a photo's (48), so char1's paper, darker on the right,
// stood out and the mask took it in (the metamorphic test's translate: end joints 264 px off). A flat digital margin
// is backdrop only in its exact colour, the photo is found as the page and the drawing looked for on it alone.
describe('a photo in a flat margin of about its paper’s colour', () => {
  it('gives the photo’s own mask, moved (up to a few pixels where the paper has the margin’s exact colour)', async () => {
    for (const name of drawingNames) {
      const photo = await loadPicture(drawingPath(name, 'texture.png'));
      const [dx, dy] = [13, 7];
      const width = photo.width + dx + 7;
      const height = photo.height + dy + 5;
      const data = new Uint8Array(4 * width * height);
      for (let i = 0; i < width * height; i++) data.set(photo.data.subarray(0, 4), 4 * i);
      for (let y = 0; y < photo.height; y++) data.set(photo.data.subarray(4 * y * photo.width, 4 * (y + 1) * photo.width), 4 * ((y + dy) * width + dx));
      const own = computeMask(photo).mask.data;
      const padded = computeMask({ width, height, data }).mask.data;
      let differ = 0;
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          const inside = x >= dx && y >= dy && x - dx < photo.width && y - dy < photo.height;
          if (padded[y * width + x] !== (inside ? own[(y - dy) * photo.width + x - dx] : 0)) differ++;
        }
      }
      expect(differ, name).toBeLessThanOrEqual(4);
    }
  });
});

describe('a digital picture is not taken for a photographed page', () => {
  /** A light card turned 7° on transparency, with a dark stick figure drawn on it; `grain` adds ±grain levels of noise. */
  const card = (grain: number): Picture => {
    const [width, height] = [300, 360];
    const data = new Uint8Array(4 * width * height);
    const [cos, sin] = [Math.cos(0.12), Math.sin(0.12)];
    let seed = 5;
    const noise = () => ((seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5) * 2 * grain;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const [u, v] = [cos * (x - 150) + sin * (y - 180), -sin * (x - 150) + cos * (y - 180)];
        if (Math.abs(u) > 120 || Math.abs(v) > 150) continue;
        const ink = Math.abs(u) < 4 && Math.abs(v) < 90 ? 1 : Math.hypot(u, v + 110) < 30 && Math.hypot(u, v + 110) > 24 ? 1 : 0;
        const level = Math.max(0, Math.min(255, Math.round((ink ? 40 : 210) + noise())));
        data.set([level, level, level, 255], 4 * (y * width + x));
      }
    }
    return { width, height, data };
  };

  it('keeps a flat-coloured card sprite on transparency whole (alpha); the same card with a photo’s grain is a page (ink)', () => {
    const flat = card(0);
    const sprite = computeMask(flat);
    expect(sprite.method).toBe('alpha');
    expect(maskIou(sprite.mask.data, alphaReference(flat))).toBeGreaterThanOrEqual(0.99);
    const photo = computeMask(card(6));
    expect(photo.method).toBe('ink');
    let area = 0;
    for (const v of photo.mask.data) area += v;
    expect(area).toBeLessThan(0.25 * 300 * 360);
  });
});
