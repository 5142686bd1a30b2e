import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Animation, AngleKey, Easing } from '../../src/animate/Animation.ts';
import { sampleAnimation } from '../../src/animate/sampleAnimation.ts';
import { applyEasing } from '../../src/animate/applyEasing.ts';
import { wrapAngle } from '../../src/animate/wrapAngle.ts';
import { frameTimes } from '../../src/animate/frameTimes.ts';
import { onionSkinPoses } from '../../src/animate/onionSkinPoses.ts';
import { keyTimes } from '../../src/animate/keyTimes.ts';

const DEG = Math.PI / 180;

function animation(keys: AngleKey[], extra: Partial<Animation> = {}): Animation {
  return { name: 't', duration: 1, fps: 10, loop: false, boneCount: 2, rotations: [{ bone: 1, keys }], figure: [], figurePivot: [0, 0], ikTargets: [], pins: [], ...extra };
}

describe('sampleAnimation', () => {
  it('turns 350° → 10° the short way, through 0°, never near 180°', () => {
    const a = animation([
      { time: 0, angle: 350 * DEG, easing: 'linear' },
      { time: 1, angle: 10 * DEG, easing: 'linear' },
    ]);
    const mid = sampleAnimation(a, 0.5).angles[1];
    expect(Math.cos(mid)).toBeCloseTo(1, 12);
    expect(wrapAngle(sampleAnimation(a, 0.25).angles[1])).toBeCloseTo(-5 * DEG, 12);
    for (let t = 0; t <= 1; t += 0.01) expect(Math.cos(sampleAnimation(a, t).angles[1])).toBeGreaterThanOrEqual(Math.cos(10 * DEG) - 1e-12);
    expect(sampleAnimation(a, 0.5).angles[0]).toBe(0); // a bone without a track stays at rest
  });

  it('holds the ends, steps, eases and loops', () => {
    const keys: AngleKey[] = [
      { time: 0.2, angle: 0.1, easing: 'step' },
      { time: 0.6, angle: 0.5, easing: 'ease-in-out' },
      { time: 1, angle: 0.9, easing: 'linear' },
    ];
    const once = animation(keys);
    expect(sampleAnimation(once, -5).angles[1]).toBe(0.1);
    expect(sampleAnimation(once, 0.1).angles[1]).toBe(0.1);
    expect(sampleAnimation(once, 0.59).angles[1]).toBe(0.1); // step holds until the next key
    expect(sampleAnimation(once, 0.6).angles[1]).toBeCloseTo(0.5, 12);
    expect(sampleAnimation(once, 0.8).angles[1]).toBeCloseTo(0.7, 12); // ease-in-out passes the midpoint at half time
    expect(sampleAnimation(once, 7).angles[1]).toBeCloseTo(0.9, 12);
    const looped = animation(keys, { loop: true });
    expect(sampleAnimation(looped, 2.8).angles[1]).toBeCloseTo(sampleAnimation(looped, 0.8).angles[1], 12);
    expect(sampleAnimation(looped, -0.2).angles[1]).toBeCloseTo(sampleAnimation(looped, 0.8).angles[1], 12);
  });

  it('interpolates by the short way for any two keys (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, u) => {
        const s = sampleAnimation(animation([{ time: 0, angle: a, easing: 'linear' }, { time: 1, angle: b, easing: 'linear' }]), u).angles[1];
        const d = wrapAngle(b - a);
        expect(Math.abs(wrapAngle(s - a))).toBeLessThanOrEqual(Math.abs(d) + 1e-9);
        expect(wrapAngle(s - (a + d * u))).toBeCloseTo(0, 9);
      }),
    );
  });

  it('turns the whole figure about its pivot and moves IK and pin targets', () => {
    const a = animation([], {
      figure: [
        { time: 0, x: 0, y: 0, angle: 0, easing: 'linear' },
        { time: 1, x: 10, y: -4, angle: Math.PI / 2, easing: 'linear' },
      ],
      figurePivot: [100, 50],
      ikTargets: [{ id: 3, keys: [{ time: 0, x: 0, y: 0, easing: 'linear' }, { time: 1, x: 8, y: 2, easing: 'linear' }] }],
      pins: [{ id: 0, keys: [{ time: 0.5, x: 5, y: 6, easing: 'step' }] }],
    });
    const m = sampleAnimation(a, 1).root;
    // The pivot moves by the offset only; a point right of it goes below it (+90° = clockwise on screen, y down).
    expect(m[0] * 100 + m[2] * 50 + m[4]).toBeCloseTo(110, 9);
    expect(m[1] * 100 + m[3] * 50 + m[5]).toBeCloseTo(46, 9);
    expect(m[0] * 101 + m[2] * 50 + m[4]).toBeCloseTo(110, 9);
    expect(m[1] * 101 + m[3] * 50 + m[5]).toBeCloseTo(47, 9);
    const pose = sampleAnimation(a, 0.5);
    expect(pose.ikTargets).toEqual([{ id: 3, x: 4, y: 1 }]);
    expect(pose.pins).toEqual([{ id: 0, x: 5, y: 6 }]);
  });
});

describe('easing, frames and onion skin', () => {
  it('every easing starts at 0 and ends at 1, monotonic', () => {
    for (const e of ['linear', 'ease-in', 'ease-out', 'ease-in-out', 'step'] as Easing[]) {
      expect(applyEasing(e, 0)).toBe(0);
      expect(applyEasing(e, 1)).toBe(1);
      for (let u = 0; u < 1; u += 0.05) expect(applyEasing(e, u + 0.05)).toBeGreaterThanOrEqual(applyEasing(e, u));
    }
    expect(applyEasing('ease-in', 0.5)).toBeLessThan(0.5);
    expect(applyEasing('ease-out', 0.5)).toBeGreaterThan(0.5);
  });

  it('gives loop frames without the closing copy, one-shot frames with the end', () => {
    expect(frameTimes({ duration: 1, fps: 4, loop: true })).toEqual([0, 0.25, 0.5, 0.75]);
    expect(frameTimes({ duration: 1, fps: 4, loop: false })).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(frameTimes({ duration: 0.01, fps: 4, loop: true })).toEqual([0]);
  });

  it('onion skin = the poses at the keys either side', () => {
    const a = animation([
      { time: 0, angle: 0, easing: 'linear' },
      { time: 0.5, angle: 1, easing: 'linear' },
      { time: 1, angle: 2, easing: 'linear' },
    ]);
    expect(keyTimes(a)).toEqual([0, 0.5, 1]);
    const skin = onionSkinPoses(a, 0.7);
    expect(skin.previousTime).toBe(0.5);
    expect(skin.previous?.angles[1]).toBeCloseTo(1, 12);
    expect(skin.nextTime).toBe(1);
    expect(skin.next?.angles[1]).toBeCloseTo(2, 12);
    expect(onionSkinPoses(a, 0).previous).toBeUndefined();
  });
});
