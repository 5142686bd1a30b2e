import type { Picture } from '../types.ts';
import { estimateBorderColour } from './estimateBorderColour.ts';
import { fillHoles } from './fillHoles.ts';
import { labelComponents } from './labelComponents.ts';
import { morphology } from './morphology.ts';

/** Least share of the picture the backdrop (joined to the border, of the border's colour) must cover. */
const LEAST_BACKDROP = 0.01;
/** A border this flat (`estimateBorderColour`'s share within 2 levels) with no spread is a digital margin. */
const EXACT_FLAT = 0.95;
/** The backdrop's tolerance on a digital margin (|ΔR| + |ΔG| + |ΔB|): its own colour, up to rounding. */
const EXACT_TOLERANCE = 2;
/** Least share of its smallest enclosing box, at any turn, that a sheet fills: a page is a quadrilateral. */
const LEAST_FILL = 0.85;
/** Least grey level of a page (its commonest): paper is light; a darker full box is a picture, not a page. */
const LEAST_PAGE_GREY = 100;
/** Least share of the picture the sheet must cover to be taken for it. */
const LEAST_SHEET = 0.2;
/** Pixels kept clear inside the sheet's edge (its shadow and the threshold's band along it). */
const EDGE_MARGIN = 2;
/**
 * Pixels kept clear inside a turned page's edge in a digital margin: turning the photo blended its edge with the
 * margin over a pixel, which reads as a line of ink all round the page (the drawings turned 25–60° on black: the
 * whole page came out as the mask, IoU 0.28–0.50). A straight page's edge in a digital margin is sharp: none.
 */
const TURNED_EDGE_MARGIN = 1;

/**
 * The sheet of paper in a photo that shows more than the paper (a table, a carpet, a white margin around the
 * page, transparent corners left by turning the photo), or null when the paper fills the frame (the usual scan or
 * close-up; then nothing changes).
 *
 * Why: the adaptive threshold reads the step from the page to a darker (or brighter) backdrop as a line of ink all
 * along the page's edge, and filling the drawing's outline then fills the whole page (a mask of half the picture,
 * or "all foreground"). The backdrop is every pixel joined to the border (4-connected) whose colour lies within
 * max(48, 2 × the border's spread) of the border's median colour (|ΔR| + |ΔG| + |ΔB|), or within 2 on a digital
 * margin (a border of one exact colour, which may be near the paper's); in the usual photo that is the paper
 * itself. The sheet is the largest remaining piece with its holes filled, and is taken for a page only when the
 * backdrop covers at least 1 % of the picture (a margin a few pixels wide round a turned page covers 3–5 %), the
 * sheet a fifth, the sheet fills at least 85 % of the smallest box that holds it at any turn (a page
 * is a quadrilateral, turned a little in the photo; a character, what remains when the border is paper, rarely
 * fills a box so), its commonest grey level is light (at least 100: paper, even in a dim photo) and it holds a
 * drawing (`holdsDrawing`). It is then eroded by 2 px (a drawing that reaches the page's edge loses those 2 px
 * there), but not in a digital margin round a straight page, whose edge is sharp (round a turned one, by 1 px: the
 * turn blended the edge). On a transparent border the sheet is the opaque part,
 * with the same tests.
 * @param picture The photo (RGBA, image pixels).
 * @param grey Its grey levels, `width * height`, 0 = black, row-major (the ink method's darkest channel).
 * @returns The sheet (`width * height` 0/1, row-major) and the page's grey level, or null.
 * @example const found = findPaper(photo, grey); if (found) for (let i = 0; i < ink.length; i++) ink[i] &= found.sheet[i];
 */
export function findPaper(picture: Picture, grey: Uint8Array): { readonly sheet: Uint8Array; readonly page: number } | null {
  const { width, height, data } = picture;
  const border = estimateBorderColour(picture);
  if (border.transparent > 0) return opaquePage(picture, grey);
  // A digital margin repeats one colour exactly: only that colour is backdrop, however near the paper's it is. Its
  // edge against the photo is sharp, with no shadow to keep clear: the sheet is not eroded.
  const digital = border.spread === 0 && border.flat >= EXACT_FLAT;
  const tolerance = digital ? EXACT_TOLERANCE : Math.max(48, 2 * border.spread);
  const near = new Uint8Array(width * height);
  for (let i = 0, j = 0; i < near.length; i++, j += 4) {
    near[i] = Math.abs(data[j] - border.r) + Math.abs(data[j + 1] - border.g) + Math.abs(data[j + 2] - border.b) <= tolerance ? 1 : 0;
  }
  const backdrop = labelComponents(near, width, height, 1, 4);
  const sheet = new Uint8Array(width * height).fill(1);
  let backdropArea = 0;
  for (let k = 0; k < backdrop.runCount; k++) {
    const r = backdrop.runs;
    if (!backdrop.touchesBorder[r[4 * k + 3]]) continue;
    sheet.fill(0, r[4 * k] * width + r[4 * k + 1], r[4 * k] * width + r[4 * k + 2]);
    backdropArea += r[4 * k + 2] - r[4 * k + 1];
  }
  if (backdropArea < LEAST_BACKDROP * width * height) return null;
  const pieces = labelComponents(sheet, width, height, 1, 4);
  let best = -1;
  for (let p = 0; p < pieces.count; p++) if (best < 0 || pieces.areas[p] > pieces.areas[best]) best = p;
  if (best < 0 || pieces.areas[best] < LEAST_SHEET * width * height) return null;
  sheet.fill(0);
  for (let k = 0; k < pieces.runCount; k++) {
    const r = pieces.runs;
    if (r[4 * k + 3] === best) sheet.fill(1, r[4 * k] * width + r[4 * k + 1], r[4 * k] * width + r[4 * k + 2]);
  }
  return pageOf(sheet, grey, width, height, digital);
}

/**
 * On a picture with a transparent border: the opaque part as a page (a photo turned to straighten it and saved with
 * transparent corners), when it covers a fifth of the picture and passes `pageOf`; else null.
 */
function opaquePage(picture: Picture, grey: Uint8Array): { readonly sheet: Uint8Array; readonly page: number } | null {
  const { width, height, data } = picture;
  const opaque = new Uint8Array(width * height);
  let area = 0;
  for (let i = 0; i < opaque.length; i++) area += opaque[i] = data[4 * i + 3] >= 128 ? 1 : 0;
  return area >= LEAST_SHEET * width * height ? pageOf(opaque, grey, width, height, false) : null;
}

/**
 * The piece as a page with a drawing on it, or null: its holes filled, it must fill at least 85 % of the smallest
 * box that holds it at any turn, its commonest grey level be light (at least 100) and it hold a drawing
 * (`holdsDrawing`); it is then eroded by `EDGE_MARGIN` px, or in a digital margin (`sharpEdge`) by none when the
 * page is straight and by `TURNED_EDGE_MARGIN` when it is turned.
 * `piece`: `width * height` 0/1, row-major (not changed); `grey`: the picture's grey levels, same layout.
 */
function pageOf(piece: Uint8Array, grey: Uint8Array, width: number, height: number, sharpEdge: boolean): { readonly sheet: Uint8Array; readonly page: number } | null {
  const filled = fillHoles(piece, width, height);
  let area = 0;
  let [x0, x1, y0, y1] = [width, 0, height, 0];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (!filled[y * width + x]) continue;
      area++;
      [x0, x1, y0, y1] = [Math.min(x0, x), Math.max(x1, x + 1), Math.min(y0, y), Math.max(y1, y + 1)];
    }
  }
  if (area === 0) return null;
  const box = smallestTurnedBox(filled, width, height, x0, x1, y0, y1);
  if (area < LEAST_FILL * box.area) return null;
  const page = paperLevel(grey, filled);
  if (page < LEAST_PAGE_GREY || !holdsDrawing(grey, filled, page)) return null;
  const margin = !sharpEdge ? EDGE_MARGIN : box.degrees === 0 ? 0 : TURNED_EDGE_MARGIN;
  return { sheet: margin > 0 ? morphology(filled, width, height, 'erode', margin) : filled, page };
}

/**
 * The area of the smallest box, turned by any whole multiple of 3°, that holds the piece (pixels), and that turn
 * (degrees, 0 … 87): its outline's pixels projected on each turned pair of axes. The rotating-calipers minimum would
 * be exact; 3° steps are within 5 % of it for any box, enough to tell a page from a figure.
 */
function smallestTurnedBox(piece: Uint8Array, width: number, height: number, x0: number, x1: number, y0: number, y1: number): { readonly area: number; readonly degrees: number } {
  const xs: number[] = [];
  const ys: number[] = [];
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = y * width + x;
      if (!piece[i]) continue;
      if (x === 0 || y === 0 || x === width - 1 || y === height - 1 || !piece[i - 1] || !piece[i + 1] || !piece[i - width] || !piece[i + width]) {
        xs.push(x);
        ys.push(y);
      }
    }
  }
  let best = Infinity;
  let bestDegrees = 0;
  for (let degrees = 0; degrees < 90; degrees += 3) {
    const [c, s] = [Math.cos((degrees * Math.PI) / 180), Math.sin((degrees * Math.PI) / 180)];
    let [u0, u1, v0, v1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (let k = 0; k < xs.length; k++) {
      const u = c * xs[k] + s * ys[k];
      const v = c * ys[k] - s * xs[k];
      [u0, u1, v0, v1] = [Math.min(u0, u), Math.max(u1, u), Math.min(v0, v), Math.max(v1, v)];
    }
    const area = (u1 - u0 + 1) * (v1 - v0 + 1);
    if (area < best) [best, bestDegrees] = [area, degrees];
  }
  return { area: best, degrees: bestDegrees };
}

/**
 * True when the sheet looks like paper with a drawing on it: at least 40 % of it within 24 grey levels of the page
 * (the paper shows), and between 0.5 % and 60 % of it more than 40 levels darker (something is drawn; a blank
 * page, or a flat box, is no page to find a drawing on).
 */
function holdsDrawing(grey: Uint8Array, sheet: Uint8Array, page: number): boolean {
  let area = 0;
  let paper = 0;
  let drawn = 0;
  for (let i = 0; i < grey.length; i++) {
    if (!sheet[i]) continue;
    area++;
    if (Math.abs(grey[i] - page) <= 24) paper++;
    else if (grey[i] < page - 40) drawn++;
  }
  return paper >= 0.4 * area && drawn >= 0.005 * area && drawn <= 0.6 * area;
}

/**
 * The page's grey level: the most common grey level of the sheet, in bins of 8 (the middle of the bin).
 * The paper dominates a page with a drawing on it, whatever the ink.
 */
function paperLevel(grey: Uint8Array, sheet: Uint8Array): number {
  const bins = new Float64Array(32);
  for (let i = 0; i < grey.length; i++) if (sheet[i]) bins[grey[i] >> 3]++;
  let best = 0;
  for (let b = 1; b < 32; b++) if (bins[b] > bins[best]) best = b;
  return best * 8 + 4;
}
