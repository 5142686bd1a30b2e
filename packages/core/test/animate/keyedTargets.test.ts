import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig, type Rig } from '../../src/index.ts';
import { buildPuppet, type Puppet } from '../../src/animate/buildPuppet.ts';
import { poseAnimation } from '../../src/animate/poseAnimation.ts';
import { posePuppet } from '../../src/animate/posePuppet.ts';
import { prepareKeyedPins } from '../../src/animate/prepareKeyedPins.ts';
import { sampleAnimation } from '../../src/animate/sampleAnimation.ts';
import { solveKeyedIK } from '../../src/animate/solveKeyedIK.ts';
import { sculptKeyedPins } from '../../src/animate/sculptKeyedPins.ts';
import { solveIK } from '../../src/ik/solveIK.ts';
import { limbChain } from '../../src/ik/limbChain.ts';
import { precomputeArap } from '../../src/arap/precomputeArap.ts';
import { solveArap } from '../../src/arap/solveArap.ts';
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { posedFrames } from '../../src/export/posedFrames.ts';
import { encodeGlb } from '../../src/export/encodeGlb.ts';
import { encodePng } from '../../src/export/encodePng.ts';
import type { Animation, Easing, PointTrack } from '../../src/animate/Animation.ts';
import { applyEasing } from '../../src/animate/applyEasing.ts';
import { JointKind } from '../../src/types.ts';
import { drawingPath, loadPicture } from '../helpers/loadPicture.ts';

let rig: Rig;
let puppet: Puppet;
let rigid: Puppet;

beforeAll(async () => {
  rig = buildRig(await loadPicture(drawingPath('char1', 'texture.png')));
  puppet = buildPuppet(rig);
  rigid = buildPuppet(rig, { deformation: 'rigid' });
});

function animationOf(p: Puppet, parts: Partial<Animation>): Animation {
  return { name: 't', duration: 2, fps: 10, loop: false, boneCount: p.hierarchy.boneHead.length, rotations: [], figure: [], figurePivot: [0, 0], ikTargets: [], pins: [], ...parts };
}

/** The limb end joint farthest from the root (a hand or a foot) and its posed position at rest. */
function limbEnd(p: Puppet): number {
  const { joints, jointKinds } = p.skeleton;
  const r = p.hierarchy.root;
  let best = -1, far = -1;
  for (let j = 0; j < jointKinds.length; j++) {
    if (jointKinds[j] !== JointKind.end || p.hierarchy.jointBone[j] < 0 || limbChain(p.hierarchy, j).length < 2) continue;
    const d = Math.hypot(joints[2 * j] - joints[2 * r], joints[2 * j + 1] - joints[2 * r + 1]);
    if (d > far) (far = d), (best = j);
  }
  return best;
}

const track = (id: number, keys: [number, number, number, Easing][], anchor?: [number, number]): PointTrack => ({
  id, keys: keys.map(([time, x, y, easing]) => ({ time, x, y, easing })), ...(anchor ? { anchor } : {}),
});

describe('keyed IK targets', () => {
  it('halfway between two keys, the pose is the IK solve at the halfway target (linear and eased)', () => {
    const j = limbEnd(puppet);
    expect(j).toBeGreaterThanOrEqual(0);
    const [x, y] = [puppet.skeleton.joints[2 * j], puppet.skeleton.joints[2 * j + 1]];
    const a = [x - 10, y + 5], b = [x + 25, y - 30];
    for (const easing of ['linear', 'ease-in'] as const) {
      const animation = animationOf(puppet, { ikTargets: [track(j, [[0, a[0], a[1], easing], [1, b[0], b[1], 'linear']])] });
      const s = applyEasing(easing, 0.5);
      const mid = [a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s];
      const rest = { angles: new Float64Array(puppet.hierarchy.boneHead.length) };
      const expected = solveIK(puppet.hierarchy, puppet.skeleton.joints, rest, j, mid[0], mid[1]);
      const angles = solveKeyedIK(puppet.hierarchy, puppet.skeleton.joints, sampleAnimation(animation, 0.5));
      expect(Array.from(angles)).toEqual(Array.from(expected.pose.angles));
      const posed = poseAnimation(puppet, animation, 0.5);
      // The hand is where the solver left it: its own residual from the halfway target (within tolerance, or the best CCD found).
      expect(Math.hypot(posed.joints[2 * j] - mid[0], posed.joints[2 * j + 1] - mid[1])).toBeCloseTo(expected.error, 9);
      expect(expected.error).toBeLessThan(0.5);
      expect(Array.from(posed.vertices)).toEqual(Array.from(posePuppet(puppet, { angles: expected.pose.angles }).vertices));
    }
  });

  it('reachable targets are met at every frame between the keys (property)', () => {
    const j = limbEnd(puppet);
    const J = puppet.skeleton.joints;
    const base = puppet.hierarchy.boneHead[limbChain(puppet.hierarchy, j)[0]];
    const [x, y] = [J[2 * j], J[2 * j + 1]];
    const [bx, by] = [J[2 * base], J[2 * base + 1]];
    // The chain reaches the ring between |longest − the others| and the sum of its bones from its base.
    const lengths = Array.from(limbChain(puppet.hierarchy, j), (k) => {
      const a = puppet.hierarchy.boneHead[k], b = puppet.hierarchy.boneTail[k];
      return Math.hypot(J[2 * b] - J[2 * a], J[2 * b + 1] - J[2 * a + 1]);
    });
    const total = lengths.reduce((a, b) => a + b, 0);
    const reach = Math.hypot(x - bx, y - by);
    const inner = Math.max(0, 2 * Math.max(...lengths) - total) / reach;
    const low = Math.min(0.9, Math.max(0.5, inner + 0.1));
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -0.6, max: 0.6, noNaN: true }), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (u, turn, t) => {
        // A target in that ring (a shorter, turned copy of base → end); the straight way to it from the end stays in the ring
        // only near the end, so the checked frames are those whose halfway target is at least `low` from the base.
        const s = low + (0.95 - low) * u;
        const ex = (x - bx) * s, ey = (y - by) * s;
        const tx = bx + Math.cos(turn) * ex - Math.sin(turn) * ey;
        const ty = by + Math.sin(turn) * ex + Math.cos(turn) * ey;
        const animation = animationOf(puppet, { ikTargets: [track(j, [[0, x, y, 'linear'], [1, tx, ty, 'linear']])] });
        const mx = x + (tx - x) * t, my = y + (ty - y) * t;
        if (Math.hypot(mx - bx, my - by) < (inner + 0.05) * reach) return true;
        const posed = poseAnimation(puppet, animation, t);
        return Math.hypot(posed.joints[2 * j] - mx, posed.joints[2 * j + 1] - my) < 0.5;
      }),
      { numRuns: 25 },
    );
  });

  it('joint limits carried by the puppet hold the chain (the target is then missed)', () => {
    const j = limbEnd(puppet);
    const chain = limbChain(puppet.hierarchy, j);
    const limits = new Float64Array(2 * puppet.hierarchy.boneHead.length).fill(NaN);
    for (const k of chain) (limits[2 * k] = -0.05), (limits[2 * k + 1] = 0.05);
    const limited = buildPuppet(rig, { limits });
    const [x, y] = [puppet.skeleton.joints[2 * j], puppet.skeleton.joints[2 * j + 1]];
    const animation = animationOf(limited, { ikTargets: [track(j, [[0, x + 60, y - 60, 'linear']])] });
    const sampled = sampleAnimation(animation, 0);
    const angles = solveKeyedIK(limited.hierarchy, limited.skeleton.joints, sampled, limited.limits);
    for (const k of chain) expect(Math.abs(angles[k])).toBeLessThanOrEqual(0.05 + 1e-12);
    expect(Array.from(poseAnimation(limited, animation, 0).joints)).toEqual(Array.from(poseSkeleton(limited.hierarchy, limited.skeleton.joints, { angles, root: sampled.root }).joints));
    // Without limits the same key is (nearly) reached: the limits made the difference.
    const free = poseAnimation(puppet, animation, 0).joints;
    expect(Math.hypot(free[2 * j] - x - 60, free[2 * j + 1] - y + 60)).toBeLessThan(Math.hypot(poseAnimation(limited, animation, 0).joints[2 * j] - x - 60, poseAnimation(limited, animation, 0).joints[2 * j + 1] - y + 60));
  });

  it('a target on a joint that is not below the root, or on no joint, is skipped', () => {
    const animation = animationOf(puppet, { ikTargets: [track(puppet.hierarchy.root, [[0, 5, 5, 'linear']]), track(99999, [[0, 5, 5, 'linear']])] });
    expect(Array.from(poseAnimation(puppet, animation, 0).vertices)).toEqual(Array.from(posePuppet(puppet, { angles: new Float64Array(animation.boneCount) }).vertices));
  });
});

describe('keyed ARAP pins', () => {
  /** Two pins: one on the limb end (dragged), one at the root (held). */
  function pinned(p: Puppet, dx: number, dy: number): { animation: Animation; anchors: number[][] } {
    const j = limbEnd(p);
    const r = p.hierarchy.root;
    const J = p.skeleton.joints;
    const hand = [J[2 * j], J[2 * j + 1]];
    const body = [J[2 * r], J[2 * r + 1]];
    const animation = animationOf(p, {
      pins: [
        track(0, [[0, body[0], body[1], 'linear'], [1, body[0], body[1], 'linear']], [body[0], body[1]]),
        track(1, [[0, hand[0], hand[1], 'linear'], [1, hand[0] + dx, hand[1] + dy, 'linear']], [hand[0], hand[1]]),
      ],
    });
    return { animation, anchors: [body, hand] };
  }

  it('halfway between two keys, the shape is the ARAP solve at the halfway targets (smooth and rigid puppets)', () => {
    for (const p of [puppet, rigid]) {
      const { animation, anchors } = pinned(p, 30, -20);
      const pins = prepareKeyedPins(p.mesh, animation)!;
      expect(pins.vertices.length).toBe(2);
      const v = pins.vertices;
      const pre = precomputeArap(p.mesh, v);
      const mid = Float64Array.of(anchors[0][0], anchors[0][1], anchors[1][0] + 15, anchors[1][1] - 10);
      const posed = poseAnimation(p, animation, 0.5, pins);
      const direct = solveArap(pre, mid);
      // Bones at rest: the skinned sculpted rest is the plain ARAP solve with the pins' vertices at the halfway targets.
      for (let i = 0; i < direct.length; i++) expect(posed.vertices[i]).toBeCloseTo(direct[i], 6);
      expect(posed.vertices[2 * v[1]]).toBeCloseTo(mid[2], 6);
      expect(posed.vertices[2 * v[1] + 1]).toBeCloseTo(mid[3], 6);
      // Each pin holds the vertex nearest its anchor.
      for (let k = 0; k < 2; k++) {
        const d = Math.hypot(p.mesh.vertices[2 * v[k]] - anchors[k][0], p.mesh.vertices[2 * v[k] + 1] - anchors[k][1]);
        for (let u = 0; u < p.mesh.vertices.length >> 1; u++) expect(Math.hypot(p.mesh.vertices[2 * u] - anchors[k][0], p.mesh.vertices[2 * u + 1] - anchors[k][1])).toBeGreaterThanOrEqual(d);
      }
    }
  });

  it('with the bones turned, the pins still land on their targets (the rest is sculpted under the skinning)', () => {
    for (const p of [puppet, rigid]) {
      const { animation } = pinned(p, 20, 10);
      const rotations = [{ bone: 0, keys: [{ time: 0, angle: 0, easing: 'linear' as const }, { time: 1, angle: 0.4, easing: 'linear' as const }] }];
      const turned = { ...animation, rotations, figure: [{ time: 0, x: 3, y: -2, angle: 0.1, easing: 'linear' as const }] };
      const pins = prepareKeyedPins(p.mesh, turned)!;
      for (const t of [0.25, 0.5, 1]) {
        const posed = poseAnimation(p, turned, t, pins);
        const targets = sampleAnimation(turned, t).pins;
        for (let k = 0; k < 2; k++) {
          const target = targets.find((x) => x.id === pins.ids[k])!;
          expect(posed.vertices[2 * pins.vertices[k]]).toBeCloseTo(target.x, 4);
          expect(posed.vertices[2 * pins.vertices[k] + 1]).toBeCloseTo(target.y, 4);
        }
      }
      // Pins at the places the bones put their vertices change nothing: the shape is plain skinning.
      const posed0 = posePuppet(p, { angles: sampleAnimation(turned, 0.5).angles, root: sampleAnimation(turned, 0.5).root });
      const still = { ...turned, pins: turned.pins.map((tr, k) => ({ ...tr, keys: [{ time: 0, x: posed0.vertices[2 * pins.vertices[k]], y: posed0.vertices[2 * pins.vertices[k] + 1], easing: 'linear' as const }] })) };
      const same = poseAnimation(p, still, 0.5, prepareKeyedPins(p.mesh, still));
      for (let i = 0; i < same.vertices.length; i++) expect(same.vertices[i]).toBeCloseTo(posed0.vertices[i], 5);
    }
  });

  it('a pin without an anchor or keys is ignored; none at all gives null', () => {
    const a = animationOf(puppet, { pins: [track(0, [[0, 1, 1, 'linear']]), track(1, [], [5, 5])] });
    expect(prepareKeyedPins(puppet.mesh, a)).toBeNull();
    const pins = pinned(puppet, 5, 5);
    const prepared = prepareKeyedPins(puppet.mesh, pins.animation)!;
    // A pin with no target at a time keeps its vertex at rest.
    const rest = sculptKeyedPins(prepared, [], puppet.weights, poseSkeleton(puppet.hierarchy, puppet.skeleton.joints, { angles: new Float64Array(a.boneCount) }).transforms);
    for (let i = 0; i < rest.length; i++) expect(rest[i]).toBeCloseTo(puppet.mesh.vertices[i], 9);
  });
});

describe('exports pose keyed targets', () => {
  it('posedFrames applies IK targets and pins frame by frame', () => {
    const j = limbEnd(puppet);
    const [x, y] = [puppet.skeleton.joints[2 * j], puppet.skeleton.joints[2 * j + 1]];
    const animation = { ...animationOf(puppet, { ikTargets: [track(j, [[0, x, y, 'linear'], [2, x + 20, y - 20, 'linear']])] }), fps: 2 };
    const frames = posedFrames(puppet, animation);
    expect(frames.times).toEqual([0, 0.5, 1, 1.5, 2]);
    frames.times.forEach((t, i) => expect(Array.from(frames.vertices[i])).toEqual(Array.from(poseAnimation(puppet, animation, t).vertices)));
    expect(frames.vertices[2]).not.toEqual(frames.vertices[0]);
  });

  it('glTF bakes keyed IK targets into the chain bones\' rotations (no rotation track needed)', async () => {
    const j = limbEnd(rigid);
    const [x, y] = [rigid.skeleton.joints[2 * j], rigid.skeleton.joints[2 * j + 1]];
    const animation = { ...animationOf(rigid, { ikTargets: [track(j, [[0, x, y, 'linear'], [2, x + 20, y - 20, 'linear']])] }), fps: 2 };
    const png = encodePng({ width: 2, height: 2, data: new Uint8Array(16).fill(255) });
    const glb = await encodeGlb(rigid, animation, png, { width: 508, height: 602 });
    const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
    const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + view.getUint32(12, true))));
    const rotations = json.animations[0].channels.filter((c: { target: { path: string } }) => c.target.path === 'rotation');
    expect(rotations.length).toBe(limbChain(rigid.hierarchy, j).length);
  });
});
