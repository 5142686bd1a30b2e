// Metamorphic tests of the whole pipeline (buildRig: mask → contour → polygon → CDT → axis → skeleton): translating,
// turning by 90° or scaling ×2 the picture moves the skeleton with it — the same counts of end and branch joints,
// and every joint of one skeleton, mapped, within a tolerance of a joint of the same kind in the other (both ways).
//
// Tolerances, in pixels of the original picture (scale ×2 is measured in the scaled frame and halved):
// - translate and rotate: the traced outline is the same point sequence moved, and simplifyContour starts it at a
//   point chosen from the shape (canonicalStart), so the polygon is exactly the moved one and so are the CDT, the
//   axis and the skeleton: 0.1 px for translate, 0.5 px for rotate (the CDT of four cocircular points, and the end
//   joints' candidate order, may differ with the turned triangle order; 0.2 px is the largest seen).
// - scale ×2: a new outline (2-pixel staircase, 0.25 px fatter), sampled as the original's scaled: simplifyContour's
//   edge length and, past a sprite's size, its Douglas–Peucker tolerance follow the shape's size, with no cap in
//   pixels, so the ×2 polygon has about as many points as the ×1 one. What each case meets is measured and written
//   down below (2 px where nothing is said), `null` marking a known change in the count of joints (a twig on either
//   side of a pruning threshold). Most of what is left is the skeleton's sensitivity to where the samples fall. End
//   joints are the score-weighted mean near the cap score's winner (`smoothCapCentre`), which moves with the samples
//   far less than the winner did (ends of the 12 sprites: 0.33–2.75 px, within 2 px on 9; before, 0.46–6.82, on 7).
// - drawings (photos on paper, ink masks): translated twice, on a flat digital margin (the top-left pixel's colour)
//   and on the paper mirrored across the edges (`translate(…, 'mirror')`). In the flat margin the photo is found as a
//   page (`findPaper`: a digital margin is backdrop only in its exact colour) and the drawing is looked for on it
//   alone, so char1, char3 and char4 come out exact; char2's paper has 141 pixels of the margin's exact colour at the
//   corner, which join the margin, one pixel of the mask differs and the end joint of its hand, a thin stroke with
//   fingers, moves to another finger (15.7 px). Before, the step from the margin to char1's darker paper read as ink
//   along the old right edge and closed the background above its hand into the mask (264 px). On mirrored paper
//   what lies beyond the border is made up: char1's hand, touching the right edge, parts into fingers and char2's
//   head on the top edge grows a bump (`null`), and the adaptive threshold sees a different neighbourhood near the
//   old edges, so the outline changes a little there and the resampling shifts along it. So each drawing is also
//   run as its own silhouette (the ink mask as an alpha picture), where translate and rotate are exact like the
//   sprites'.
import { describe, expect, it } from 'vitest';
import { buildRig, type Rig, type RigOptions } from '../../src/pipeline/buildRig.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind, type Picture } from '../../src/types.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import { drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';
import { paintShapes, paintStickFigure } from '../helpers/paintShapes.ts';
import { rotate90, scale2, translate, type PictureTransform } from './transformPicture.ts';

const shift = translate(13, 7);
const shiftOnPaper = translate(13, 7, 'mirror');
const transforms: readonly PictureTransform[] = [shift, rotate90, scale2];
const exact = 0.1;
const turned = 0.5;
const tight = 2;

/** Per transform name: the tolerance for end and branch joints, or null for a known change of count. */
type Bounds = Readonly<Record<string, readonly [number | null, number | null] | undefined>>;
/** Translate and rotate exact, scale ×2 within `scaled` (ends, branches). */
const moved = (scaled: readonly [number | null, number | null] = [tight, tight]): Bounds => ({
  [shift.name]: [exact, exact],
  [rotate90.name]: [turned, turned],
  [scale2.name]: scaled,
});

/** A figure with a bent arm raised, the other hanging, legs apart: no symmetry to lean on. */
const bentFigure = () =>
  paintShapes({
    width: 260,
    height: 300,
    capsules: [[130, 50, 130, 50, 26], [130, 80, 130, 190, 24], [130, 100, 200, 120, 10], [200, 120, 215, 50, 9], [130, 105, 60, 150, 11], [120, 180, 90, 280, 13], [140, 180, 175, 275, 13]],
  });
/** What the generated figures meet under scale ×2 (measured): [end, branch]. */
const generatedScaled: Record<string, readonly [number, number]> = {
  // A hand's end joint: a round cap of radius 14 under a Douglas–Peucker tolerance of 1.4 px at ×1 (2.9 at ×2) is a
  // few chords. The cap score's winner among them moved 3.72 px; its score-weighted mean (`smoothCapCentre`) 1.13 px.
  'stick figure 300 px': [1.5, 1.5], // 1.13, 1.22
  'stick figure 256 px': [1, 1], // 0.36, 0.67 (was 1.32)
  'bent figure': [1, 1], // 0.35, 0.82 (was 2.56)
};
const tightSprites = ['adventurer_cheer1', 'adventurer_jump', 'flyMan_stand', 'mouse_walk', 'player_stand', 'player_walk1', 'soldier_walk1', 'spikeMan_walk1', 'zombie_stand'];
/** What the other sprites meet under scale ×2 (measured): [end, branch]. */
const looseSprites: Record<string, readonly [number | null, number | null]> = {
  // The ears taper to their tips: along an ear the cap score has no sharp maximum.
  bunny1_jump: [3, tight], // 2.75 (was 2.56)
  // Both stubby feet are limbs now (pruneBranches' protrusion test): 4 ends at ×1 and ×2. Before, one foot was
  // pruned and the body's end joint tipped from the other foot to the body's centre at ×2: 62.0 px. An ear: 2.40 px.
  bunny1_stand: [3, tight], // 2.40 (was 3.85)
  // The dome's round back is a ridge of near-equal cap scores (the winner alone moved 6.82 px along it).
  ladyBug_walk: [2.5, tight], // 2.16
};
/** What the drawings meet (measured), ink masks, translate on flat and on mirrored paper. */
const drawings: Record<string, Bounds> = {
  // char1's right hand touches the right border: on mirrored paper 6 of its pixels in column 507 differ, and the
  // hand then parts into two fingers (6 ends, 4 branch points; 5 ends within 10.1 px while edges were capped at 8 px).
  // ×2: the head's end joint, under spiky hair (a crown of near-equal cap scores), moves 5.79 px (3.48 before
  // `smoothCapCentre`).
  char1: { [shift.name]: [exact, exact], [shiftOnPaper.name]: [null, null], [rotate90.name]: [turned, turned], [scale2.name]: [6, 5.5] }, // ×2: 5.79, 4.88
  // ×2: a hand drawn as one thin stroke with fingers (2 px wide): 6.56 px (5.71 before).
  char2: { [shift.name]: [16, 3], [shiftOnPaper.name]: [null, null], [rotate90.name]: [turned, turned], [scale2.name]: [7, 3] }, // 15.73, 2.94; 6.56, 2.55
  char3: { [shift.name]: [exact, exact], [shiftOnPaper.name]: [5, 2.5], [rotate90.name]: [turned, turned], [scale2.name]: [4, 3.5] }, // 4.75, 1.96; 3.46, 2.91
  char4: { [shift.name]: [exact, exact], [shiftOnPaper.name]: [7, 1.5], [rotate90.name]: [turned, turned], [scale2.name]: [2.5, 1] }, // 6.69, 1.28; 1.87, 0.72
};
/** What the drawings' silhouettes (their ink masks as alpha pictures) meet under scale ×2 (measured). */
const silhouettesScaled: Record<string, readonly [number, number]> = {
  char1: [1, 0.5], // 0.74, 0.18 (was 8.21, 2.27)
  char2: [3.5, 2.5], // 3.31, 2.22 (was 7.54, 1.80)
  char3: [0.5, 0.5], // 0.36, 0.36 (was 6.70, 0.83)
  char4: [2, 2.5], // 1.61, 2.24 (was 5.64, 1.10)
};

/** The picture's ink mask as a picture: opaque black on transparent. */
function silhouette(picture: Picture): Picture {
  const { mask } = computeMask(picture, { method: 'ink' });
  const data = new Uint8Array(4 * mask.width * mask.height);
  for (let i = 0; i < mask.data.length; i++) if (mask.data[i]) data[4 * i + 3] = 255;
  return { width: mask.width, height: mask.height, data };
}

/** Joint positions of one kind. */
function jointsOf(rig: Rig, kind: JointKind): [number, number][] {
  const { joints, jointKinds } = rig.skeleton;
  const out: [number, number][] = [];
  for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === kind) out.push([joints[2 * j], joints[2 * j + 1]]);
  return out;
}

/** The symmetric Hausdorff distance between two point sets (Infinity when one is empty and the other not). */
function hausdorff(a: readonly [number, number][], b: readonly [number, number][]): number {
  const oneWay = (p: readonly [number, number][], q: readonly [number, number][]) =>
    Math.max(0, ...p.map(([x, y]) => Math.min(...q.map(([u, v]) => Math.hypot(u - x, v - y)))));
  return Math.max(oneWay(a, b), oneWay(b, a));
}

/** Runs one case: the counts agree and the mapped joints match within the bounds (null: the counts may differ). */
function expectMoves(name: string, picture: Picture, transform: PictureTransform, bounds: readonly [number | null, number | null], options: RigOptions = {}): void {
  const before = buildRig(picture, options);
  const after = buildRig(transform.apply(picture), options);
  expect(checkSkeleton(after.skeleton, { axis: after.axis, mesh: after.mesh, allowCycles: after.holes.length > 0 })).toEqual([]);
  expect(after.holes.length, `${name} ${transform.name}: holes honoured`).toBe(before.holes.length);
  const unit = transform.name === scale2.name ? 2 : 1;
  const figures: string[] = [];
  [JointKind.end, JointKind.branch].forEach((kind, i) => {
    const mapped = jointsOf(before, kind).map(([x, y]) => transform.mapPoint(x, y, picture));
    const found = jointsOf(after, kind);
    const distance = hausdorff(mapped, found) / unit;
    figures.push(`${kind === JointKind.end ? 'ends' : 'branches'} ${mapped.length}→${found.length} ${distance.toFixed(2)} px`);
    const bound = bounds[i];
    if (bound === null) return;
    expect(found.length, `${name} ${transform.name}: count of kind ${kind}`).toBe(mapped.length);
    expect(distance, `${name} ${transform.name}: joints of kind ${kind}`).toBeLessThanOrEqual(bound);
  });
  console.log(`${name} ${transform.name}: ${figures.join(', ')}${bounds.includes(null) ? ' (known change of count)' : ''}`);
}

describe('the skeleton moves with the picture', () => {
  const generated: [string, () => Picture][] = [
    ['stick figure 300 px', () => paintStickFigure(300).picture],
    ['stick figure 256 px', () => paintStickFigure(256).picture],
    ['bent figure', bentFigure],
  ];
  for (const [name, paint] of generated) {
    const bounds = moved(generatedScaled[name]);
    for (const transform of transforms) {
      it(`${name}, ${transform.name}: same ends and branch points, within ${bounds[transform.name]!.join(' / ')} px`, () => {
        expectMoves(name, paint(), transform, bounds[transform.name]!);
      });
    }
  }

  for (const name of kenneyNames) {
    const scaled = looseSprites[name] ?? (tightSprites.includes(name) ? ([tight, tight] as const) : undefined);
    if (!scaled) throw new Error(`no bounds for sprite ${name}`);
    it(`kenney ${name}: translate and rotate exact, scale within ${scaled.join(' / ')} px`, async () => {
      const picture = await loadPicture(kenneyPath(name));
      const bounds = moved(scaled);
      for (const transform of transforms) expectMoves(name, picture, transform, bounds[transform.name]!);
    });
  }

  for (const [name, bounds] of Object.entries(drawings)) {
    it(`drawing ${name}: measured bounds, ink masks`, async () => {
      const picture = await loadPicture(drawingPath(name, 'texture.png'));
      for (const transform of [shift, shiftOnPaper, rotate90, scale2]) {
        expectMoves(name, picture, transform, bounds[transform.name]!, { mask: { method: 'ink' } });
      }
    });
  }

  for (const [name, scaled] of Object.entries(silhouettesScaled)) {
    it(`drawing ${name} as a silhouette: translate and rotate exact, scale within ${scaled.join(' / ')} px`, async () => {
      const picture = silhouette(await loadPicture(drawingPath(name, 'texture.png')));
      const bounds = moved(scaled);
      for (const transform of transforms) expectMoves(`${name} silhouette`, picture, transform, bounds[transform.name]!);
    });
  }
});
