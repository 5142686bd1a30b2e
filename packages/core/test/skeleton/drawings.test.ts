// On the drawings: the real pipeline (computeMask on texture.png → contours → polygon → CDT → axis → skeleton)
// against the annotated hands and feet of char_cfg.yaml; debug overlays go to /tmp/skel-debug/.
import { describe, expect, it } from 'vitest';
import { mkdirSync, readFileSync } from 'node:fs';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind, type Mask, type Skeleton } from '../../src/types.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';
import { countKind } from './synthetic.ts';
import { drawSkeleton } from './drawSkeleton.ts';

const debugDir = '/tmp/skel-debug';
mkdirSync(debugDir, { recursive: true });

/** The named joints of a char_cfg.yaml (its `- loc: [x, y]` then `name:` entries), parsed by a regex. */
function annotatedJoints(yaml: string): Map<string, [number, number]> {
  const joints = new Map<string, [number, number]>();
  const entry = /-\s*loc:\s*\n\s*-\s*(-?[\d.]+)\s*\n\s*-\s*(-?[\d.]+)\s*\n\s*name:\s*(\S+)/g;
  for (const m of yaml.matchAll(entry)) joints.set(m[3], [Number(m[1]), Number(m[2])]);
  return joints;
}

function pointSegmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const length2 = dx * dx + dy * dy;
  const t = length2 === 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / length2));
  return Math.hypot(ax + t * dx - px, ay + t * dy - py);
}

/** Distance from (x, y) to the nearest bone that ends in an end joint. */
function distanceToLimbBone(skeleton: Skeleton, x: number, y: number): number {
  const { joints, bones, jointKinds } = skeleton;
  let best = Infinity;
  for (let k = 0; k < bones.length; k += 2) {
    const a = bones[k];
    const b = bones[k + 1];
    if (jointKinds[a] !== JointKind.end && jointKinds[b] !== JointKind.end) continue;
    best = Math.min(best, pointSegmentDistance(x, y, joints[2 * a], joints[2 * a + 1], joints[2 * b], joints[2 * b + 1]));
  }
  return best;
}

function maskHeight(mask: Mask): number {
  let top = mask.height;
  let bottom = -1;
  for (let y = 0; y < mask.height; y++) {
    for (let x = 0; x < mask.width; x++) {
      if (!mask.data[y * mask.width + x]) continue;
      top = Math.min(top, y);
      bottom = Math.max(bottom, y);
      break;
    }
  }
  return bottom - top + 1;
}

describe('skeleton on the animated drawings', () => {
  for (const name of drawingNames) {
    it(`${name}: hands and feet lie near limb bones, at most 10 ends`, async () => {
      const picture = await loadPicture(drawingPath(name, 'texture.png'));
      const rig = buildRig(picture);
      const { skeleton, axis } = rig;
      expect(checkSkeleton(skeleton, { axis, allowCycles: rig.holes.length > 0 })).toEqual([]);
      // Connected, so its cycles are bones − joints + 1: one loop round each hole honoured, none otherwise.
      expect(skeleton.bones.length / 2 - skeleton.jointKinds.length + 1).toBe(rig.holes.length);
      const mask = computeMask(picture).mask;
      const height = maskHeight(mask);
      const joints = annotatedJoints(readFileSync(drawingPath(name, 'char_cfg.yaml'), 'utf8'));
      const limbs = [...joints].filter(([joint]) => /(hand|foot)$/.test(joint));
      expect(limbs).toHaveLength(4);
      const ratios = limbs.map(([, [x, y]]) => distanceToLimbBone(skeleton, x, y) / height);
      const ends = countKind(skeleton, JointKind.end);
      console.log(
        `${name}: ends ${ends}, branch points ${countKind(skeleton, JointKind.branch)}, bends ${countKind(skeleton, JointKind.bend)},`,
        `max hand/foot distance / height ${Math.max(...ratios).toFixed(3)} (${limbs.map(([j], i) => `${j} ${ratios[i].toFixed(3)}`).join(', ')})`,
      );
      await drawSkeleton(`${debugDir}/${name}.png`, mask, null, axis, skeleton, limbs.map(([, [x, y]]) => [x, y, 0, 255, 255] as const));
      for (const ratio of ratios) expect(ratio).toBeLessThanOrEqual(0.08);
      expect(ends).toBeLessThanOrEqual(10);
    });
  }
});

describe('skeleton on the kenney sprites', () => {
  it('gives every sprite a sound skeleton with few ends', async () => {
    const lines: string[] = [];
    for (const name of kenneyNames) {
      const picture = await loadPicture(kenneyPath(name));
      const rig = buildRig(picture);
      expect(checkSkeleton(rig.skeleton, { axis: rig.axis, allowCycles: rig.holes.length > 0 })).toEqual([]);
      // Connected, so its cycles are bones − joints + 1: one loop round each hole honoured, none otherwise.
      expect(rig.skeleton.bones.length / 2 - rig.skeleton.jointKinds.length + 1, name).toBe(rig.holes.length);
      const ends = countKind(rig.skeleton, JointKind.end);
      lines.push(`${name} ${ends}`);
      expect(ends).toBeLessThanOrEqual(10);
      const data = new Uint8Array(picture.width * picture.height);
      for (let i = 0; i < data.length; i++) data[i] = picture.data[4 * i + 3] > 127 ? 1 : 0;
      await drawSkeleton(`${debugDir}/${name}.png`, { width: picture.width, height: picture.height, data }, null, rig.axis, rig.skeleton);
    }
    console.log(`kenney ends: ${lines.join(', ')}`);
  });
});
