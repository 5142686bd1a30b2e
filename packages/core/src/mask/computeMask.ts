import type { Mask, MaskMethod, Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import { alphaRuns } from './alphaRuns.ts';
import { checkerBackground } from './checkerBackground.ts';
import { colourRuns } from './colourRuns.ts';
import { estimateBorderColour } from './estimateBorderColour.ts';
import { fitBorderGradient } from './fitBorderGradient.ts';
import { rampRuns } from './rampRuns.ts';
import { fillHoles } from './fillHoles.ts';
import { hasTransparency } from './hasTransparency.ts';
import { darkestChannel, inkForeground, type FoundPaper } from './inkForeground.ts';
import { findPaper } from './findPaper.ts';
import { keepLargestPiece, type KeptPiece } from './keepLargestPiece.ts';
import { labelComponents } from './labelComponents.ts';
import { maskOfLargestPiece, type LargestPiece } from './maskOfLargestPiece.ts';
import { medianStrokeWidth } from './medianStrokeWidth.ts';
import { dropSpecks } from './dropSpecks.ts';
import type { RunList } from './pushRun.ts';

/** Options of `computeMask`; every field has a default. */
export interface MaskOptions {
  /**
   * How to tell the character from its background. `'auto'` (default) picks:
   * - `'alpha'` when some pixel is transparent (alpha ≤ 127); the inside of line art drawn on a
   *   transparent background (an outline, see below) is filled;
   * - else `'background'` on a two-colour checkerboard behind the character (a sprite saved with its
   *   editor's transparency pattern; `checkerBackground`): what is joined to the border in either colour;
   * - else `'ink'` when the border looks like photographed paper: its colours vary (median
   *   |ΔR| + |ΔG| + |ΔB| from the border's colour above `paperSpread`, 4 × that on a picture under 160 px a side,
   *   unless its stretches clear of the character are flat: 60 % of them within 2 of that colour),
   *   or vary a little (at least 2) everywhere (under half of the border within 2 of that colour: the faint grain
   *   of a dim photo; not tested under 160 px a side);
   * - `'background'` on a linear colour ramp instead when the border follows one to within 2 levels nearly
   *   everywhere (a sprite saved on a digital gradient, `fitBorderGradient`), before the test for paper;
   * - else `'background'` on the flat border colour, switching to `'ink'` when what differs from it
   *   is an outline drawing: thin lines (mean horizontal run under max(8, larger side / 40) px)
   *   whose enclosed holes are larger than the lines themselves; or a sheet of paper (a page
   *   photographed on a table: a piece covering a fifth of the picture and 45 % of its bounding box); or a drawing
   *   on paper that overexposure clipped to flat white (a border of 200 or more in each channel, strokes under a
   *   fifth of the piece's size wide by `medianStrokeWidth`, with a photo's grain in them; not under 160 px a side).
   */
  readonly method?: 'auto' | MaskMethod;
  /** `'ink'`: ink pieces smaller than this fraction of the largest ink piece are dropped before gaps are closed. Default 0.005. (Every method keeps only the largest piece in the end.) */
  readonly speckFraction?: number;
  /** Smallest foreground accepted, in pixels; a smaller largest piece raises `NO_FOREGROUND`. Default 16. */
  readonly minArea?: number;
  /** `'background'`: colour distance |ΔR| + |ΔG| + |ΔB| (0 … 765) above which a pixel is foreground. Default 48 (raised to 4 × the border's spread on noisy borders; 30 against a checkerboard). */
  readonly tolerance?: number;
  /** `'auto'`: border spread (see `method`) above which the border is paper and the method `'ink'`. Default 6. */
  readonly paperSpread?: number;
  /** `'ink'`: ink threshold, in noise deviations of the paper below its local brightness. Default 4.5. */
  readonly inkContrast?: number;
  /** `'ink'`: half the side of the square window over which the paper's brightness is averaged, as a fraction of the picture's larger side. Default 1/16. */
  readonly inkWindow?: number;
  /** `'ink'`: radius in pixels of the closing that bridges gaps in the outline (gaps up to about twice that close). Default max(3, drawing size / 150), the drawing size being the larger side of the ink's bounding box. */
  readonly closeRadius?: number;
  /** `'ink'`: pixels added around the filled drawing so that it holds the whole stroke, as hand-made masks do. Default drawing size / 275 (about 2 px for a 600 px drawing). */
  readonly grow?: number;
  /**
   * Keep every 8-connected piece at least `minPieceArea` of the largest piece's area instead of the largest
   * piece only (`buildRig` with `pieces: true` gives each its own skeleton). Default false.
   */
  readonly keepPieces?: boolean;
  /** With `keepPieces`: pieces smaller than this fraction of the largest piece are specks and dropped. Default 0.02. */
  readonly minPieceArea?: number;
}

/** The mask found and the method that found it. */
export interface MaskResult {
  readonly mask: Mask;
  readonly method: MaskMethod;
  /**
   * The mask's foreground runs (see `RunList`: row, first column, end column exclusive, image pixels; sorted by row
   * then column), exactly its pixels set to 1, when the method found the mask as runs (`'alpha'` and `'background'`
   * without `keepPieces`): `traceContours(mask, runs)` then need not scan the mask again. Absent otherwise.
   */
  readonly runs?: RunList;
}

/**
 * Finds the character in a picture: a 0/1 mask holding exactly one 8-connected piece (the largest;
 * smaller pieces and specks are dropped), or with `keepPieces` every piece of at least `minPieceArea` of
 * the largest (the checks for no foreground or all foreground then apply to the largest piece). The `'alpha'` and `'background'` methods keep real holes;
 * `'ink'` fills the inside of the drawn outline.
 * @throws HoneError `NO_FOREGROUND` when nothing (or less than `minArea` pixels) stands out from the
 *   background or the picture is one flat colour; `ALL_FOREGROUND` when every pixel is foreground;
 *   `BAD_ARGUMENT` when the picture's data does not hold `width × height × 4` bytes or an option is
 *   not a finite number ≥ 0 (or not a known method).
 * @example const { mask, method } = computeMask(picture); // method: 'alpha' for a PNG sprite
 */
export function computeMask(picture: Picture, options: MaskOptions = {}): MaskResult {
  const { width, height, data } = picture;
  if (!(width > 0 && height > 0) || data.length !== width * height * 4) {
    throw new HoneError('BAD_ARGUMENT', `picture data holds ${data.length} bytes, expected ${width} × ${height} × 4`);
  }
  checkOptions(options);
  const method = options.method ?? 'auto';
  const measured = estimateBorderColour(picture);
  // A sprite's border is transparent: the quick check settles most alpha pictures at once.
  if (method === 'alpha' || (method === 'auto' && measured.transparent > 0)) return fromAlpha(picture, options);
  if (method === 'auto') {
    // A checkerboard baked in behind a sprite: its two colours are the background.
    const checker = checkerBackground(picture, options.tolerance ?? 30);
    if (checker) return finish(picture, checker, 'background', options);
  }
  // A digital gradient behind a sprite (a sky): the border follows a linear ramp to within 2 levels nearly
  // everywhere. What differs from the ramp is the character, as on a flat colour.
  const ramp = method !== 'ink' && measured.spread >= 2 ? fitBorderGradient(picture) : null;
  const gradient = ramp && ramp.flat >= RAMP_FLAT ? ramp : null;
  // No ramp: a character covering most of the border leaves its commonest colour the background's.
  const border = !gradient && measured.commonest ? measured.commonest : measured;
  // Paper: a border that varies (the grain and light of a photo). A dim photo's grain is faint (char3 at 0.4 of its
  // brightness: spread 4), but it is everywhere, where a flat colour, even saved as JPEG, repeats exactly.
  // A small picture (a sprite cropped tight) is held to more (see SMALL).
  const small = Math.max(width, height) < SMALL;
  const grainy = border.spread >= 2 && border.flat < 0.5 && !small;
  // A border whose clear stretches are flat is a digital colour, however much JPEG rings round the character
  // (bunny1_stand on blue, JPEG 75: spread 8, 84 % flat; photographed paper is at most 35 % flat, dimmed or not).
  const digital = border.flat >= DIGITAL_FLAT;
  const paper = method === 'auto' && !gradient && ((border.spread > (small ? SMALL_PAPER : 1) * (options.paperSpread ?? 6) && !digital) || grainy);
  if (method === 'ink' || paper) {
    if (paper && hasTransparency(picture)) return fromAlpha(picture, options);
    return finish(picture, ink(picture, options), 'ink', options);
  }
  const found = gradient
    ? rampRuns(picture, gradient.coefficients, options.tolerance ?? 48)
    : colourRuns(picture, border.r, border.g, border.b, Math.max(options.tolerance ?? 48, 4 * border.spread));
  if (method === 'auto' && found.transparent > 0) return fromAlpha(picture, options);
  const kept = keepPieces(found, width, height, options);
  const fg = kept.mask;
  if (kept.area === 0) {
    // Half-transparent everywhere: the alpha says what the subject is (here: all of it).
    if (method === 'auto' && hasAnyAlpha(picture)) return fromAlpha(picture, options);
    // One flat colour: a blank page, not a character filling the frame.
    throw new HoneError('NO_FOREGROUND', 'the picture is one flat colour: no character stands out from the background');
  }
  if (method === 'auto' && isOutline(fg, width, height, kept)) return finish(picture, ink(picture, options), 'ink', options);
  // Both tests below ask whether the piece looks photographed: one look serves both.
  let photographed: boolean | undefined;
  const looksLikePhoto = () => (photographed ??= looksPhotographed(picture, kept));
  const sheet = method === 'auto' ? sheetOf(picture, kept, looksLikePhoto) : null;
  if (sheet) return finish(picture, ink(picture, options, sheet), 'ink', options);
  if (method === 'auto' && !small && isDrawingOnClippedPaper(picture, border, kept, looksLikePhoto)) return finish(picture, ink(picture, options), 'ink', options);
  return check(picture, fg, kept.area, 'background', options, kept.pieceRuns);
}

/**
 * Pictures smaller than this on their larger side (pixels) are not tested for a dim photo's faint grain, and read as
 * paper only at `SMALL_PAPER` times the paper spread: a sprite cropped tight leaves little border clear of its JPEG
 * ringing (mouse_walk, 58×35, JPEG 90 on white: spread 3, flat 0.36; ladyBug_walk, 61×34, JPEG 90 on #f4f4f4:
 * spread 9), nobody photographs a drawing that small, and a small drawing on flat paper still reaches `'ink'`
 * through the outline test.
 */
const SMALL = 160;
const SMALL_PAPER = 4;
/** `BorderColour.flat` from which a varying border is a digital colour that a JPEG rang round, not paper. */
const DIGITAL_FLAT = 0.6;

const numericOptions = ['minPieceArea', 'speckFraction', 'minArea', 'tolerance', 'paperSpread', 'inkContrast', 'inkWindow', 'closeRadius', 'grow'] as const;

function checkOptions(options: MaskOptions): void {
  const method = options.method;
  if (method !== undefined && method !== 'auto' && method !== 'alpha' && method !== 'background' && method !== 'ink') {
    throw new HoneError('BAD_ARGUMENT', `unknown mask method "${String(method)}" (expected auto, alpha, background or ink)`);
  }
  for (const name of numericOptions) {
    const v = options[name];
    if (v !== undefined && !(typeof v === 'number' && Number.isFinite(v) && v >= 0)) {
      throw new HoneError('BAD_ARGUMENT', `mask option ${name} must be a finite number >= 0, got ${String(v)}`);
    }
  }
}

/**
 * Least share of the border (of its pixels near the ramp) within 2 levels of a fitted linear ramp for the border to be
 * a digital gradient: 1.00 for the sprites laid on a gradient, at most 0.68 for the drawings' photos, even at a fifth
 * of their brightness.
 */
const RAMP_FLAT = 0.8;
/** Most share of neighbouring pixels of one exact colour in a photo (the drawings: 0.05–0.53, dim or not; sprites 0.70–0.93). */
const PHOTO_SAME_COLOUR = 0.6;

/** Pixel pairs `looksPhotographed` looks at, at most: enough for a share, few enough to cost little on any picture. */
const PHOTO_PAIRS = 16384;

/**
 * True when the piece's pixels look photographed: under `PHOTO_SAME_COLOUR` of its horizontally neighbouring pixel
 * pairs share one exact colour. A digital sprite is flat colour, a photo's grain makes neighbours differ. About
 * 128 rows spread over the picture (those crossing the piece's box), and at most `PHOTO_PAIRS` pairs, are enough.
 */
function looksPhotographed(picture: Picture, piece: { readonly mask: Uint8Array; readonly box: readonly [number, number, number, number] }): boolean {
  const { width, height, data } = picture;
  const { mask } = piece;
  // Only the piece's box holds its pixels: the same rows and pairs as a scan of the whole picture.
  const [x0, y0, x1, y1] = piece.box;
  let pairs = 0;
  let same = 0;
  const step = Math.max(1, Math.floor(height / 128));
  for (let y = Math.ceil(y0 / step) * step; y < y1 && pairs < PHOTO_PAIRS; y += step) {
    for (let x = x0, i = y * width + x0; x + 1 < x1; x++, i++) {
      if (!mask[i] || !mask[i + 1]) continue;
      pairs++;
      if (data[4 * i] === data[4 * i + 4] && data[4 * i + 1] === data[4 * i + 5] && data[4 * i + 2] === data[4 * i + 6]) same++;
    }
  }
  return pairs > 0 && same < PHOTO_SAME_COLOUR * pairs;
}

function fromAlpha(picture: Picture, options: MaskOptions): MaskResult {
  const { width, height } = picture;
  const kept = keepPieces(alphaRuns(picture), width, height, options);
  const fg = kept.mask;
  // Line art on a transparent background: the lines are opaque, the inside is not. Fill it, as
  // the ink method would; a sprite's own holes are far smaller than the sprite and stay.
  if (options.method !== 'alpha' && kept.area > 0 && isOutline(fg, width, height, kept)) {
    const filled = fillHoles(fg, width, height);
    return finish(picture, filled, 'alpha', options);
  }
  // A photo of a page whose corners are transparent (turned to straighten it, then saved): the opaque part is the
  // page, not the character (`findPaper`). The drawing on it is found by the ink method, on the page alone. First
  // a cheap look: boxy (`isBoxy`) and photographed (`looksPhotographed`).
  if (options.method !== 'alpha' && isBoxy(kept, width, height) && looksPhotographed(picture, kept)) {
    const found = foundPaper(picture);
    if (found) return finish(picture, ink(picture, options, found), 'ink', options);
  }
  return check(picture, fg, kept.area, 'alpha', options, kept.pieceRuns);
}

function ink(picture: Picture, options: MaskOptions, found?: FoundPaper): Uint8Array {
  return inkForeground(picture, {
    window: options.inkWindow ?? 1 / 16,
    contrast: options.inkContrast ?? 4.5,
    speckFraction: options.speckFraction ?? 0.005,
    closeRadius: options.closeRadius,
    grow: options.grow,
  }, found);
}

/**
 * True when the piece is drawn lines around a shape: thin (its mean horizontal run is short for the
 * picture's size) and enclosing more area in its holes than it covers itself. A thick ring stays a
 * silhouette with a hole.
 */
function isOutline(fg: Uint8Array, width: number, height: number, kept: KeptPiece): boolean {
  if (kept.area / kept.runs > Math.max(8, Math.max(width, height) / 40)) return false;
  const background = labelComponents(fg, width, height, 0, 4);
  let holes = 0;
  for (let i = 0; i < background.count; i++) if (!background.touchesBorder[i]) holes += background.areas[i];
  return holes > kept.area;
}

/**
 * When what stands out from a flat border is a sheet of paper with a drawing on it (a photo of a page on a table,
 * `findPaper`), the page found (for the ink method), else null: first a cheap look, a piece covering at least a
 * twentieth of the picture that looks photographed (`looksPhotographed`). A page on a table, or a photo in a flat
 * digital margin of about its paper's colour (a canvas widened with a picked colour), has a photo's grain; a flat
 * silhouette has none, and `findPaper` (20 ms on a 1024×1024 silhouette, 90 % of its mask's time) is not run.
 */
function sheetOf(picture: Picture, piece: LargestPiece, photographed: () => boolean): FoundPaper | null {
  if (!(piece.area >= 0.05 * picture.width * picture.height && photographed())) return null;
  return foundPaper(picture);
}

/** Least of the border's red, green and blue for paper that overexposure may have clipped (`isDrawingOnClippedPaper`). */
const CLIPPED_PAPER = 200;
/**
 * Most median stroke width (`medianStrokeWidth`), as a share of the piece's larger side, of a drawing on clipped paper:
 * the drawings, brightened ×1.3 … ×2.5, measure 0.010–0.125 (char3's crayon the most); the sprites saved as JPEG on
 * white, at their size or enlarged ×4, 0.29–0.75.
 */
const DRAWN_STROKE = 0.2;

/**
 * True when what stands out from a bright, flat border is a drawing photographed on paper that the exposure clipped to
 * white, not a sprite: drawn strokes (thin for the piece's size, `DRAWN_STROKE`) with a photo's grain in them
 * (`looksPhotographed`). The background method keeps what is ink and loses what is paper inside the outline:
 * char1 brightened ×2 came out as its outline (IoU 0.40), char4 ×1.6 as its lines (0.58), char3 ×2 as crayon with
 * paper showing through (0.85). The ink method closes and fills them (0.99, 0.94, 0.99). A JPEG's ringing makes a
 * sprite look photographed too, but its body is wide.
 */
function isDrawingOnClippedPaper(picture: Picture, border: { readonly r: number; readonly g: number; readonly b: number }, piece: LargestPiece, photographed: () => boolean): boolean {
  if (Math.min(border.r, border.g, border.b) < CLIPPED_PAPER || !photographed()) return false;
  const [x0, y0, x1, y1] = piece.box;
  return medianStrokeWidth(piece.mask, picture.width, picture.height, piece.box) < DRAWN_STROKE * Math.max(x1 - x0, y1 - y0);
}

/**
 * Least share of its box (axis-aligned, or along the diagonals) that a page fills, at any turn, for `findPaper` to
 * look at it (which then measures it against its smallest box at any turn). The axis-aligned box alone, at 0.6, lost
 * every page turned more than about 20° (the drawings turned 25–60° with transparent corners came out as the whole
 * page: 2 ends); a sheet of A4 turned 45° fills 0.49 of it.
 */
const BOXY = 0.45;

/** The piece covers a fifth of the picture and `BOXY` of its box, axis-aligned or diagonal: it may be a page (the cheap look before `findPaper`). */
function isBoxy(piece: LargestPiece, width: number, height: number): boolean {
  if (!(piece.area >= 0.2 * width * height)) return false;
  const [x0, y0, x1, y1] = piece.box;
  if (piece.area >= BOXY * (x1 - x0) * (y1 - y0)) return true;
  // Turned near 45°, a page fills the box of the diagonals (x + y, x − y) better: with the axis-aligned box, a sheet up
  // to three times as long as wide fills 45 % of one of them at any turn. Each row's first and last pixel bound it.
  const { mask } = piece;
  let [sumLow, sumHigh, differenceLow, differenceHigh] = [Infinity, -Infinity, Infinity, -Infinity];
  for (let y = y0; y < y1; y++) {
    const row = y * width;
    let first = x0;
    while (first < x1 && !mask[row + first]) first++;
    if (first === x1) continue;
    let last = x1 - 1;
    while (!mask[row + last]) last--;
    sumLow = Math.min(sumLow, first + y);
    sumHigh = Math.max(sumHigh, last + y);
    differenceLow = Math.min(differenceLow, first - y);
    differenceHigh = Math.max(differenceHigh, last - y);
  }
  // (x, y) ↦ (x + y, x − y) doubles areas.
  return piece.area >= (BOXY * (sumHigh - sumLow + 1) * (differenceHigh - differenceLow + 1)) / 2;
}

/** `findPaper` on the picture, with the grey levels it was found on (what the ink method takes), or null. */
function foundPaper(picture: Picture): FoundPaper | null {
  const grey = darkestChannel(picture);
  const paper = findPaper(picture, grey);
  return paper ? { grey, paper } : null;
}

/** Keeps the largest piece of `fg` (or, with `keepPieces`, every piece but specks) and checks it. */
function finish(picture: Picture, fg: Uint8Array, method: MaskMethod, options: MaskOptions): MaskResult {
  const { width, height } = picture;
  if (options.keepPieces) {
    dropSpecks(fg, width, height, options.minPieceArea ?? 0.02);
    return check(picture, fg, largestArea(fg, width, height), method, options);
  }
  return check(picture, fg, keepLargestPiece(fg, width, height).area, method, options);
}

/** `maskOfLargestPiece`, or with `keepPieces` the mask of every piece but specks, sized by its largest piece. */
function keepPieces(list: RunList, width: number, height: number, options: MaskOptions): LargestPiece {
  const largest = maskOfLargestPiece(list, width, height);
  if (!options.keepPieces || largest.area === 0) return largest;
  const { runs, runCount } = list;
  const mask = new Uint8Array(width * height);
  for (let k = 0; k < runCount; k++) {
    const row = runs[4 * k] * width;
    mask.fill(1, row + runs[4 * k + 1], row + runs[4 * k + 2]);
  }
  dropSpecks(mask, width, height, options.minPieceArea ?? 0.02);
  return { mask, area: largest.area, runs: largest.runs, box: largest.box };
}

function largestArea(fg: Uint8Array, width: number, height: number): number {
  const pieces = labelComponents(fg, width, height, 1, 8);
  let best = 0;
  for (let i = 0; i < pieces.count; i++) best = Math.max(best, pieces.areas[i]);
  return best;
}

/** Checks that the kept piece of `area` pixels is neither nothing nor everything; `runs`, when given, are `fg`'s runs. */
function check(picture: Picture, fg: Uint8Array, area: number, method: MaskMethod, options: MaskOptions, runs?: RunList): MaskResult {
  const { width, height } = picture;
  if (area === width * height) {
    const why = method === 'alpha' ? 'no pixel is transparent' : 'nothing in it looks like background';
    throw new HoneError('ALL_FOREGROUND', `the whole picture is foreground (${method} method): ${why}`);
  }
  const minArea = options.minArea ?? 16;
  if (area < minArea) {
    const why = method === 'alpha' ? 'every pixel is transparent' : method === 'ink' ? 'no ink darker than the paper' : 'nothing differs from the background colour';
    throw new HoneError('NO_FOREGROUND', `no foreground found (${method} method): ${why}${area > 0 ? ` beyond a speck of ${area} px` : ''}`);
  }
  const mask = { width, height, data: fg };
  return runs ? { mask, method, runs } : { mask, method };
}

/** True when some pixel is not fully opaque. */
function hasAnyAlpha(picture: Picture): boolean {
  const { data } = picture;
  for (let j = 3; j < data.length; j += 4) if (data[j] < 255) return true;
  return false;
}
