// The pick → rotate → draw chain on the real pictures in ../shared/data (kenney sprites, the four drawings).
import { describe, it, expect } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { rotatePart } from '../../src/deform/rotatePart.ts';
import { posePicture } from '../../src/render/posePicture.ts';
import { JointKind } from '../../src/types.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

const inputs = [...kenneyNames.map((n) => [n, kenneyPath(n)]), ...drawingNames.map((n) => [n, drawingPath(n, 'texture.png')])];

describe.each(inputs)('pick, rotate and draw on %s', (_, path) => {
  it('rest pose = the picture; a click near each end moves its part and leaves far pixels alone', async () => {
    const picture = await loadPicture(path);
    const { width, height } = picture;
    const rig = buildRig(picture);
    const { mask } = computeMask(picture);
    const { mesh, skeleton } = rig;
    // Same pixel: equal where the picture is opaque; where it is translucent, within 2 per channel (it is
    // composited over the filled background, whose alpha rounds to 0 or 1) or both fully transparent.
    const same = (p: { data: Uint8Array | Uint8ClampedArray }, i: number) => {
      const a = picture.data[4 * i + 3];
      if (a === 0 || p.data[4 * i + 3] === 0) return a === p.data[4 * i + 3] || Math.max(a, p.data[4 * i + 3]) <= 2;
      const tolerance = a === 255 ? 0 : 2;
      for (let c = 0; c < 4; c++) if (Math.abs(p.data[4 * i + c] - picture.data[4 * i + c]) > tolerance) return false;
      return true;
    };
    const rest = posePicture(picture, mask, mesh.vertices, mesh.vertices, mesh.triangles);
    let restDiffs = 0;
    for (let i = 0; i < width * height; i++) if (!same(rest, i)) restDiffs++;
    expect(restDiffs).toBe(0);
    for (let j = 0; j < skeleton.jointKinds.length; j++) {
      if (skeleton.jointKinds[j] !== JointKind.end) continue;
      const part = pickPart(skeleton, mesh, skeleton.joints[2 * j] + 0.5, skeleton.joints[2 * j + 1] + 0.5);
      expect(part.triangles.length).toBeGreaterThan(0);
      const px = skeleton.joints[2 * part.pivotJoint], py = skeleton.joints[2 * part.pivotJoint + 1];
      const deformed = rotatePart(mesh.vertices, mesh.triangles, part.triangles, px, py, Math.PI / 6);
      const out = posePicture(picture, mask, mesh.vertices, deformed, mesh.triangles);
      expect([out.width, out.height]).toEqual([width, height]);
      // Far = more than 8 px outside the box, at rest and posed, of every triangle with a moved vertex (the
      // region and the hinge triangles that stretch): the skirt's miter reach (2 × 2 px), the simplified
      // polygon's distance to the traced boundary (up to ~2 px at a corner) and the bilinear footprint (1 px).
      let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
      const isMoved = (v: number) => deformed[2 * v] !== mesh.vertices[2 * v] || deformed[2 * v + 1] !== mesh.vertices[2 * v + 1];
      for (let t = 0; t < mesh.triangles.length / 3; t++) {
        const corners = [0, 1, 2].map((k) => mesh.triangles[3 * t + k]);
        if (!corners.some(isMoved)) continue;
        for (const v of corners) {
          for (const p of [deformed, mesh.vertices]) [x0, y0, x1, y1] = [Math.min(x0, p[2 * v]), Math.min(y0, p[2 * v + 1]), Math.max(x1, p[2 * v]), Math.max(y1, p[2 * v + 1])];
        }
      }
      let farDiffs = 0;
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          if (x > x0 - 8 && x < x1 + 8 && y > y0 - 8 && y < y1 + 8) continue;
          if (!same(out, y * width + x)) farDiffs++;
        }
      }
      expect(farDiffs).toBe(0);
    }
  });
});
