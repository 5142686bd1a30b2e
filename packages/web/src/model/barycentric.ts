import type { TriMesh } from '../../../core/src/types.ts';

/**
 * Barycentric coordinates of points in given triangles of the rest mesh, so that they can follow the
 * deformed mesh. `points` is `[x0, y0, ...]`; `triangles[i]` is point i's triangle or -1.
 * Returns `[t, w0, w1, w2]` per point (t = -1: the point does not follow the mesh).
 */
export function bindPoints(mesh: TriMesh, points: Float64Array, triangles: Int32Array): Float64Array {
  const n = points.length / 2;
  const out = new Float64Array(4 * n);
  const v = mesh.vertices;
  for (let i = 0; i < n; i++) {
    const t = triangles[i];
    out[4 * i] = t;
    if (t < 0) continue;
    const a = mesh.triangles[3 * t], b = mesh.triangles[3 * t + 1], c = mesh.triangles[3 * t + 2];
    const w = weights(points[2 * i], points[2 * i + 1], v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], v[2 * c], v[2 * c + 1]);
    out[4 * i + 1] = w[0];
    out[4 * i + 2] = w[1];
    out[4 * i + 3] = w[2];
  }
  return out;
}

/** Places bound points on deformed vertices; unbound points keep their rest place from `rest`. */
export function placePoints(mesh: TriMesh, binding: Float64Array, rest: Float64Array, vertices: Float64Array): Float64Array {
  const n = binding.length / 4;
  const out = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const t = binding[4 * i];
    if (t < 0) {
      out[2 * i] = rest[2 * i];
      out[2 * i + 1] = rest[2 * i + 1];
      continue;
    }
    const a = mesh.triangles[3 * t], b = mesh.triangles[3 * t + 1], c = mesh.triangles[3 * t + 2];
    const w0 = binding[4 * i + 1], w1 = binding[4 * i + 2], w2 = binding[4 * i + 3];
    out[2 * i] = w0 * vertices[2 * a] + w1 * vertices[2 * b] + w2 * vertices[2 * c];
    out[2 * i + 1] = w0 * vertices[2 * a + 1] + w1 * vertices[2 * b + 1] + w2 * vertices[2 * c + 1];
  }
  return out;
}

/** The triangle of `mesh` (with `vertices` in place of its own) that holds (x, y), or -1. */
export function triangleAt(mesh: TriMesh, vertices: Float64Array, x: number, y: number): number {
  const tris = mesh.triangles;
  for (let t = 0; t < tris.length / 3; t++) {
    const a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
    const w = weights(x, y, vertices[2 * a], vertices[2 * a + 1], vertices[2 * b], vertices[2 * b + 1], vertices[2 * c], vertices[2 * c + 1]);
    if (w[0] >= -1e-9 && w[1] >= -1e-9 && w[2] >= -1e-9) return t;
  }
  return -1;
}

function weights(x: number, y: number, ax: number, ay: number, bx: number, by: number, cx: number, cy: number): [number, number, number] {
  const d = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy);
  if (Math.abs(d) < 1e-12) return [1 / 3, 1 / 3, 1 / 3];
  const w0 = ((by - cy) * (x - cx) + (cx - bx) * (y - cy)) / d;
  const w1 = ((cy - ay) * (x - cx) + (ax - cx) * (y - cy)) / d;
  return [w0, w1, 1 - w0 - w1];
}
