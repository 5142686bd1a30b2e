// Bug found with a held-out style family (fish, none tuned on): a limb that widens to a straight end (a fan tail)
// got two end joints, one in each corner of the end (23 of 24 random fish; `mergeFlatEnds` now joins them). Here:
// random fish, an elliptic body with a trapezoid tail ending straight, with or without two thin fins, turned by up
// to ±20°; expected one end joint on the tail, near its centre line, and one at the nose (plus one per fin). The
// controls keep their two ends: a tail forked by a deep notch (two lobes) and a T (two arms square to the body).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind, type Picture } from '../../src/types.ts';
import { insidePolygon } from '../helpers/insidePolygon.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import { jointsOfKind } from './synthetic.ts';
import { segmentDistance } from '../../src/cuts/segmentDistance.ts';

interface Fish {
  /** Half-axes of the body, pixels. */
  readonly a: number;
  readonly b: number;
  /** Tail: length, half-width where it meets the body and at its straight end, pixels. */
  readonly tail: number;
  readonly neck: number;
  readonly half: number;
  /** A notch cut into the tail's end, as a fraction of the tail's length (0: straight). */
  readonly notch: number;
  readonly fins: boolean;
  /** Turn of the whole fish, degrees. */
  readonly turn: number;
}

const size = { width: 560, height: 380 };
const centre = { x: 330, y: 190 };

/** The fish's outline pieces in picture pixels: the tail polygon, and the transform of the fish's own frame. */
function place(f: Fish) {
  const c = Math.cos((f.turn * Math.PI) / 180);
  const s = Math.sin((f.turn * Math.PI) / 180);
  const at = (x: number, y: number): [number, number] => [centre.x + c * x - s * y, centre.y + s * x + c * y];
  const root = -f.a + 15;
  const end = root - f.tail;
  const corners: [number, number][] = [[root, -f.neck], [end, -f.half], ...(f.notch > 0 ? [[end + f.notch * f.tail, 0] as [number, number]] : []), [end, f.half], [root, f.neck]];
  return { at, tail: Float64Array.from(corners.flatMap(([x, y]) => at(x, y))), end, c, s };
}

/** Paints the fish (opaque black on white) and says where its tail's end and nose are. */
function paintFish(f: Fish): { picture: Picture; tailAxis: [number, number, number, number]; nose: [number, number] } {
  const { at, tail, end } = place(f);
  const fins: Capsule[] = f.fins ? [[...at(0, -f.b + 5), ...at(-30, -f.b - 50), 8], [...at(0, f.b - 5), ...at(-30, f.b + 50), 8]] : [];
  const body = paintShapes({ ...size, capsules: fins });
  const c = Math.cos((f.turn * Math.PI) / 180);
  const s = Math.sin((f.turn * Math.PI) / 180);
  for (let y = 0; y < size.height; y++) {
    for (let x = 0; x < size.width; x++) {
      const u = c * (x - centre.x) + s * (y - centre.y);
      const v = -s * (x - centre.x) + c * (y - centre.y);
      if ((u / f.a) ** 2 + (v / f.b) ** 2 <= 1 || insidePolygon(tail, x, y)) body.data.set([0, 0, 0, 255], 4 * (y * size.width + x));
    }
  }
  return { picture: body, tailAxis: [...at(-f.a, 0), ...at(end, 0)], nose: at(f.a, 0) };
}

const fish = fc.record({
  a: fc.integer({ min: 90, max: 130 }),
  b: fc.integer({ min: 45, max: 70 }),
  tail: fc.integer({ min: 70, max: 120 }),
  neck: fc.integer({ min: 8, max: 16 }),
  half: fc.integer({ min: 30, max: 60 }),
  fins: fc.boolean(),
  turn: fc.integer({ min: -20, max: 20 }),
});

describe('a limb that ends straight gets one end joint, not one per corner', () => {
  it('random fish with a fan tail: one end on the tail (near its centre line) and one at the nose, plus one per fin (30 fish)', () => {
    const failures: string[] = [];
    fc.assert(
      fc.property(fish, (spec) => {
        const f: Fish = { ...spec, notch: 0 };
        const { picture, tailAxis, nose } = paintFish(f);
        const ends = jointsOfKind(buildRig(picture).skeleton, JointKind.end);
        const want = f.fins ? 4 : 2;
        // The tail's end joint: the end nearest the tail's straight end, within a quarter of its half-width of the centre line.
        const tailEnd = ends.reduce((best, e) => (Math.hypot(e[0] - tailAxis[2], e[1] - tailAxis[3]) < Math.hypot(best[0] - tailAxis[2], best[1] - tailAxis[3]) ? e : best), ends[0]);
        const offAxis = segmentDistance(tailEnd[0], tailEnd[1], tailAxis[0], tailAxis[1], tailAxis[2], tailAxis[3]);
        const atNose = ends.some((e) => Math.hypot(e[0] - nose[0], e[1] - nose[1]) < f.b);
        if (ends.length !== want || offAxis > f.half / 4 || !atNose) failures.push(`${JSON.stringify(f)}: ${ends.length} ends (want ${want}), tail end ${offAxis.toFixed(1)} px off its centre line${atNose ? '' : ', none at the nose'}`);
        return true;
      }),
      { numRuns: 30, seed: 2026 },
    );
    console.log(`fish: ${30 - failures.length} of 30 right${failures.map((f) => `\n  ${f}`).join('')}`);
    // Measured: 0 of 30 before mergeFlatEnds, 29 of 30 with it, 30 of 30 once corners of the body are pruned too
    // (`isBodyCorner`): the last miss was a long tail that flares little (32 px half-width, 107 px long), with
    // fins, whose two corners were still two ends.
    expect(failures).toEqual([]);
  }, 120_000);

  it('a tail forked by a deep notch keeps both lobes: two ends on the tail', () => {
    const { picture, tailAxis } = paintFish({ a: 110, b: 55, tail: 100, neck: 12, half: 50, notch: 0.5, fins: false, turn: 0 });
    const ends = jointsOfKind(buildRig(picture).skeleton, JointKind.end);
    expect(ends).toHaveLength(3);
    const onTail = ends.filter((e) => e[0] < tailAxis[0]);
    expect(onTail).toHaveLength(2);
    // One lobe above the centre line, one below.
    expect(Math.sign(onTail[0][1] - tailAxis[1]) * Math.sign(onTail[1][1] - tailAxis[1])).toBe(-1);
  });

  it('a T (two arms square to the body, a flat top between them) keeps both arms', () => {
    const width = 300;
    const picture = paintShapes({ width, height: 300, capsules: [] });
    for (let y = 0; y < 300; y++) for (let x = 0; x < width; x++) if ((y >= 40 && y < 80 && x >= 30 && x < 270) || (x >= 130 && x < 170 && y >= 40 && y < 270)) picture.data.set([0, 0, 0, 255], 4 * (y * width + x));
    const ends = jointsOfKind(buildRig(picture).skeleton, JointKind.end);
    expect(ends).toHaveLength(3);
    expect(ends.some(([x]) => x < 80)).toBe(true);
    expect(ends.some(([x]) => x > 220)).toBe(true);
  });
});
