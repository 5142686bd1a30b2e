// The three kenney sprites whose arm or leg closes a loop, rigged with holes honoured and kept as holes (openContacts
// false: by default `openContactHoles` opens these contacts, see test/polygon/openContactHoles.test.ts).
import { describe, it, expect, beforeAll } from 'vitest';
import { buildRig, type Rig } from '../../src/pipeline/buildRig.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { checkAxis } from '../../src/check/checkAxis.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import { JointKind } from '../../src/types.ts';
import { loadPicture, kenneyPath, kenneyNames } from '../helpers/loadPicture.ts';
import { insidePolygon } from '../helpers/insidePolygon.ts';

const withHoles = ['adventurer_jump', 'player_walk1', 'soldier_walk1'] as const;

describe('kenney sprites with a hole, holes honoured', () => {
  const rigs = new Map<string, Rig>();
  beforeAll(async () => {
    for (const name of withHoles) rigs.set(name, buildRig(await loadPicture(kenneyPath(name)), { holes: true, openContacts: false }));
  });

  it('exactly these three sprites have a hole the rig honours', async () => {
    const found: string[] = [];
    for (const name of kenneyNames) {
      const rig = rigs.get(name) ?? buildRig(await loadPicture(kenneyPath(name)), { holes: true, openContacts: false });
      if (rig.holes.length > 0) found.push(name);
    }
    expect(found).toEqual([...withHoles]);
  });

  for (const name of withHoles) {
    it(`${name}: the CDT tiles polygon − hole (checkTriMesh with holes), no triangle inside the hole`, () => {
      const rig = rigs.get(name)!;
      expect(rig.holes).toHaveLength(1);
      expect(checkTriMesh(rig.mesh, rig.polygon, rig.holes)).toEqual([]);
      const { vertices: v, triangles: t } = rig.mesh;
      for (let k = 0; k < t.length / 3; k++) {
        const x = (v[2 * t[3 * k]] + v[2 * t[3 * k + 1]] + v[2 * t[3 * k + 2]]) / 3;
        const y = (v[2 * t[3 * k] + 1] + v[2 * t[3 * k + 1] + 1] + v[2 * t[3 * k + 2] + 1]) / 3;
        expect(insidePolygon(rig.holes[0].points, x, y), `triangle ${k}`).toBe(false);
      }
      // The traced hole is in the mask: its pixels are background.
      expect(traceContours(rig.mask!).holes.length).toBe(1);
    });

    it(`${name}: the axis and the skeleton have one loop round the hole (as documented: a loop, cut by the pick)`, () => {
      const rig = rigs.get(name)!;
      expect(checkAxis(rig.axis, rig.mesh, 1)).toEqual([]);
      expect(checkSkeleton(rig.skeleton, { axis: rig.axis, mesh: rig.mesh, allowCycles: true })).toEqual([]);
      expect(rig.skeleton.bones.length / 2 - rig.skeleton.jointKinds.length + 1).toBe(1);
    });

    it(`${name}: picking near each limb end moves that limb: its end's triangle, under half of the shape; no pick about a branch joint takes everything`, () => {
      const rig = rigs.get(name)!;
      const { joints, jointKinds, bones, jointTriangles } = rig.skeleton;
      const count = rig.mesh.triangles.length / 3;
      let ends = 0;
      for (let b = 0; b < bones.length / 2; b++) {
        for (const [end, other] of [[bones[2 * b], bones[2 * b + 1]], [bones[2 * b + 1], bones[2 * b]]]) {
          const x = 0.75 * joints[2 * end] + 0.25 * joints[2 * other];
          const y = 0.75 * joints[2 * end + 1] + 0.25 * joints[2 * other + 1];
          const part = pickPart(rig.skeleton, rig.mesh, x, y);
          // Turning about a branch joint moves one of its sides, never all the rest (about a limb end or a bend on
          // the loop, with the click near the body, the paper's rule moves the whole body).
          if (jointKinds[part.pivotJoint] === JointKind.branch) expect(part.triangles.length).toBeLessThan(count - 1);
          expect(part.triangles.includes(jointTriangles[part.pivotJoint])).toBe(false);
          if (jointKinds[end] !== JointKind.end || part.bone !== b) continue;
          ends++;
          expect(part.tipJoint).toBe(end);
          expect(part.triangles.includes(jointTriangles[end])).toBe(true);
          expect(part.triangles.length).toBeLessThan(count / 2);
        }
      }
      expect(ends).toBeGreaterThanOrEqual(3);
    });
  }
});
