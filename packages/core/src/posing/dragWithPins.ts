import type { TriMesh } from '../types.ts';
import { precomputeArap } from '../arap/precomputeArap.ts';
import { solveArap } from '../arap/solveArap.ts';
import { HoneError } from '../errors.ts';
import { nearestVertex } from '../math/nearestVertex.ts';
import { precomputeUntangling, untangleTriangles } from '../skin/untangleTriangles.ts';

/**
 * ARAP manipulation (Igarashi et al. 2005) on a mesh: vertices nearest the pins stay; the vertex nearest
 * (x, y) is dragged to (targetX, targetY); triangles ARAP folds are then unfolded where moving the other
 * vertices can (`untangleTriangles`; the pins and the dragged vertex stay). All coordinates in image pixels.
 * @param mesh The mesh to deform (usually the refined deformation mesh).
 * @param pins `[x0, y0, ...]` pin positions; each snaps to its nearest vertex.
 * @returns The deformed vertices `[x0, y0, ...]` and the vertex ids used as handles (pins, then the dragged one).
 * @throws HoneError `BAD_COORDINATES` for non-finite points.
 */
export function dragWithPins(mesh: TriMesh, pins: Float64Array, x: number, y: number, targetX: number, targetY: number) {
  if (![x, y, targetX, targetY, ...pins].every(Number.isFinite)) throw new HoneError('BAD_COORDINATES', 'ARAP needs finite points');
  const dragged = nearestVertex(mesh.vertices, x, y);
  const handles: number[] = [];
  for (let i = 0; i + 1 < pins.length; i += 2) {
    const v = nearestVertex(mesh.vertices, pins[i], pins[i + 1]);
    if (v !== dragged && !handles.includes(v)) handles.push(v);
  }
  handles.push(dragged);
  const targets = new Float64Array(2 * handles.length);
  handles.forEach((v, k) => {
    targets[2 * k] = mesh.vertices[2 * v];
    targets[2 * k + 1] = mesh.vertices[2 * v + 1];
  });
  targets[2 * handles.length - 2] = targetX;
  targets[2 * handles.length - 1] = targetY;
  const vertices = solveArap(precomputeArap(mesh, Int32Array.from(handles)), targets);
  const movable = new Uint8Array(mesh.vertices.length >> 1).fill(1);
  for (const v of handles) movable[v] = 0;
  untangleTriangles(precomputeUntangling(mesh.triangles, mesh.vertices, movable), vertices);
  return { vertices, handles: Int32Array.from(handles) };
}
