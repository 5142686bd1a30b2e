import type { Picture } from '../types.ts';
import { adaptiveThreshold } from './adaptiveThreshold.ts';
import { dropSpecks } from './dropSpecks.ts';
import { fillHoles } from './fillHoles.ts';
import { findPaper } from './findPaper.ts';
import { morphology } from './morphology.ts';

/** `darkestChannel` of a picture and `findPaper` on it, computed once. */
export interface FoundPaper {
  readonly grey: Uint8Array;
  readonly paper: ReturnType<typeof findPaper>;
}

/** Settings of the ink method (`computeMask` gives the defaults). */
export interface InkSettings {
  /** Window of the paper estimate, as a fraction of the picture's larger side. */
  readonly window: number;
  /** Ink threshold in units of the paper's noise deviation. */
  readonly contrast: number;
  /** Ink pieces smaller than this fraction of the largest ink piece are dropped before closing. */
  readonly speckFraction: number;
  /** Radius in pixels of the closing that bridges gaps in the outline; by default max(3, drawing size / 150). */
  readonly closeRadius?: number;
  /** Pixels added all around the filled shape so that it holds the whole stroke; by default drawing size / 275. */
  readonly grow?: number;
}

/**
 * Foreground of a drawing on paper: ink by adaptive thresholding (only on the sheet when the photo shows more
 * than the paper, `findPaper`), specks dropped, gaps in the outline closed, the drawing grown a little and the
 * inside of its outline filled.
 *
 * The grey level is the darkest of R, G and B, so coloured fills (yellow crayon: low blue) count as
 * ink as well as pencil and marker; transparent pixels read as white paper. The closing and the
 * growth scale with the drawing's size (the larger side of the ink's bounding box), so the same
 * drawing photographed at another resolution gives the same mask.
 * @param known The grey levels and `findPaper`'s answer when the caller has them already (else computed).
 * @returns A new `width * height` 0/1 mask, row-major (possibly several pieces).
 * @example inkForeground(photo, { window: 1 / 16, contrast: 4.5, speckFraction: 0.005 })
 */
export function inkForeground(picture: Picture, settings: InkSettings, known?: FoundPaper): Uint8Array {
  const { width, height } = picture;
  const grey = known?.grey ?? darkestChannel(picture);
  // A photo that shows the table round the page (`findPaper`): the drawing is found on the page alone, cropped to
  // it and with blank paper beyond its edge, as if the photo were of the page (else the step to the backdrop reads
  // as a line of ink along the page's edge, and a drawing touching that edge is not closed by the picture's).
  const paper = known ? known.paper : findPaper(picture, grey);
  if (!paper) return inkOnGrey(grey, width, height, settings);
  const { sheet, page } = paper;
  let [x0, x1, y0, y1] = [width, 0, height, 0];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (!sheet[y * width + x]) continue;
      [x0, x1, y0, y1] = [Math.min(x0, x), Math.max(x1, x + 1), Math.min(y0, y), Math.max(y1, y + 1)];
    }
  }
  const [w, h] = [x1 - x0, y1 - y0];
  const crop = new Uint8Array(w * h);
  const onPage = new Uint8Array(w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = (y + y0) * width + x + x0;
      onPage[y * w + x] = sheet[i];
      crop[y * w + x] = sheet[i] ? grey[i] : page;
    }
  }
  // The paper's brightness is estimated from the page alone: beyond its edge the picture ends, as at a photo's
  // border. Blank paper there instead set a step against a page darker at its edge (a shadow, the vignetting of a
  // photo turned to straighten it) that read as a line of ink, and closed the gap between two legs reaching it.
  const found = inkOnGrey(crop, w, h, settings, onPage);
  // Only what lies on the page: the fill can reach off a page turned in the photo, into its box's corners.
  const out = new Uint8Array(width * height);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) out[(y + y0) * width + x + x0] = found[y * w + x] & sheet[(y + y0) * width + x + x0];
  return out;
}

/** `inkForeground` on grey levels (0 = black), `width * height`, row-major; `region` as `adaptiveThreshold`'s. */
function inkOnGrey(grey: Uint8Array, width: number, height: number, settings: InkSettings, region?: Uint8Array): Uint8Array {
  const radius = settings.window * Math.max(width, height);
  const { ink } = adaptiveThreshold(grey, width, height, { radius, contrast: settings.contrast, region });
  dropSpecks(ink, width, height, settings.speckFraction);
  const size = inkSize(ink, width, height);
  const close = settings.closeRadius ?? Math.max(3, size / 150);
  const grow = settings.grow ?? size / 275;
  // Closing by `close` then growing by `grow`, in two passes instead of three: dilate by the larger,
  // then erode by the difference (the same up to the rounding of concave corners). Growing before
  // filling, as a grown filled shape could enclose new little holes (between fingers).
  const r = Math.max(close, grow);
  const dilated = morphology(ink, width, height, 'dilate', r);
  const grown = morphology(dilated, width, height, 'erode', r - grow);
  return fillHoles(grown, width, height);
}

/**
 * min(R, G, B) composited over white: 0 = black … 255 = white or transparent.
 * @param picture RGBA, image pixels.
 * @returns `width * height` grey levels, row-major.
 * @example darkestChannel(photo)[0] // 231 on cream paper
 */
export function darkestChannel(picture: Picture): Uint8Array {
  const { data } = picture;
  const n = picture.width * picture.height;
  const grey = new Uint8Array(n);
  for (let i = 0, j = 0; i < n; i++, j += 4) {
    const m = Math.min(data[j], data[j + 1], data[j + 2]);
    const a = data[j + 3];
    grey[i] = 255 - ((((255 - m) * a + 127) / 255) | 0);
  }
  return grey;
}

/** The larger side of the bounding box of the ink, in pixels (0 when there is none). */
function inkSize(ink: Uint8Array, width: number, height: number): number {
  let x0 = width, x1 = -1, y0 = height, y1 = -1;
  for (let y = 0; y < height; y++) {
    const row = y * width;
    const first = ink.indexOf(1, row);
    if (first < 0 || first >= row + width) continue;
    const last = ink.lastIndexOf(1, row + width - 1);
    if (y0 === height) y0 = y;
    y1 = y;
    if (first - row < x0) x0 = first - row;
    if (last - row > x1) x1 = last - row;
  }
  return y1 < 0 ? 0 : Math.max(x1 - x0 + 1, y1 - y0 + 1);
}
