// Test-only: draws a mask, its mesh, axis and skeleton into a PNG (sharp) for looking at.
import sharp from 'sharp';
import type { ChordalAxis, Mask, Skeleton, TriMesh } from '../../src/types.ts';
import { JointKind } from '../../src/types.ts';

/** Extra marks: [x, y, r, g, b] discs (e.g. annotated hands and feet). */
export type Mark = readonly [number, number, number, number, number];

/** Writes mask (grey), mesh edges (light), axis (blue), bones (red) and joints (end green, branch yellow, bend magenta). */
export async function drawSkeleton(
  path: string,
  mask: Mask,
  mesh: TriMesh | null,
  axis: ChordalAxis | null,
  skeleton: Skeleton,
  marks: readonly Mark[] = [],
): Promise<void> {
  const { width, height } = mask;
  const rgb = new Uint8Array(width * height * 3);
  for (let i = 0; i < width * height; i++) rgb.fill(mask.data[i] ? 110 : 30, 3 * i, 3 * i + 3);
  const plot = (x: number, y: number, c: readonly number[]) => {
    const xi = Math.round(x);
    const yi = Math.round(y);
    if (xi < 0 || yi < 0 || xi >= width || yi >= height) return;
    rgb.set(c, 3 * (yi * width + xi));
  };
  const line = (x0: number, y0: number, x1: number, y1: number, c: readonly number[], thick = 0) => {
    const n = Math.ceil(Math.hypot(x1 - x0, y1 - y0)) + 1;
    for (let i = 0; i <= n; i++) {
      const x = x0 + ((x1 - x0) * i) / n;
      const y = y0 + ((y1 - y0) * i) / n;
      for (let dy = -thick; dy <= thick; dy++) for (let dx = -thick; dx <= thick; dx++) plot(x + dx, y + dy, c);
    }
  };
  const disc = (x: number, y: number, r: number, c: readonly number[]) => {
    for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) if (dx * dx + dy * dy <= r * r) plot(x + dx, y + dy, c);
  };
  if (mesh) {
    const v = mesh.vertices;
    for (let t = 0; t < mesh.triangles.length; t += 3) {
      for (let k = 0; k < 3; k++) {
        const a = mesh.triangles[t + k];
        const b = mesh.triangles[t + ((k + 1) % 3)];
        line(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], [150, 150, 150]);
      }
    }
  }
  if (axis) {
    const v = axis.vertices;
    for (let e = 0; e < axis.edges.length; e += 2) {
      const a = axis.edges[e];
      const b = axis.edges[e + 1];
      line(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], [60, 120, 255]);
    }
  }
  const j = skeleton.joints;
  for (let k = 0; k < skeleton.bones.length; k += 2) {
    const a = skeleton.bones[k];
    const b = skeleton.bones[k + 1];
    line(j[2 * a], j[2 * a + 1], j[2 * b], j[2 * b + 1], [255, 40, 40], 1);
  }
  const colours: Record<number, number[]> = {
    [JointKind.end]: [40, 255, 40],
    [JointKind.branch]: [255, 230, 0],
    [JointKind.bend]: [255, 0, 255],
  };
  for (let i = 0; i < skeleton.jointKinds.length; i++) disc(j[2 * i], j[2 * i + 1], 4, colours[skeleton.jointKinds[i]]);
  for (const [x, y, r, g, b] of marks) {
    disc(x, y, 5, [0, 0, 0]);
    disc(x, y, 3, [r, g, b]);
  }
  await sharp(Buffer.from(rgb), { raw: { width, height, channels: 3 } }).png().toFile(path);
}
