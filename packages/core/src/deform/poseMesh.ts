import { HoneError } from '../errors.ts';
import { rotatePart } from './rotatePart.ts';

/** One rotation of a pose: a part's triangles turned about its pivot. */
export interface PartRotation {
  /** Triangle ids of the part (as `PickedPart.triangles`). */
  readonly region: Uint32Array;
  /** Pivot x in the rest mesh's image pixels. */
  readonly pivotX: number;
  /** Pivot y in the rest mesh's image pixels. */
  readonly pivotY: number;
  /** Radians, positive = clockwise on screen. */
  readonly angle: number;
}

/**
 * Applies several part rotations to a rest mesh in sequence (forward kinematics over nested parts).
 *
 * Pivots are given at rest. A part whose region lies wholly inside an earlier part's region (a forearm
 * after its arm) is a child of it: its pivot is carried along by that earlier rotation before it turns.
 * Listing children before their parents gives the same pose (2D rotations commute), so the order of
 * the list only matters between parts that overlap without nesting.
 *
 * @param vertices Rest positions `[x0, y0, ...]`, image pixels; not modified.
 * @param triangles 3 vertex ids per triangle.
 * @param rotations The rotations, applied first to last.
 * @returns The deformed positions, a new array of the same layout.
 * @throws HoneError as {@link rotatePart}.
 * @example poseMesh(mesh.vertices, mesh.triangles, [{ region: arm.triangles, pivotX: 50, pivotY: 40, angle: 0.5 }])
 */
export function poseMesh(vertices: Float64Array, triangles: Uint32Array, rotations: readonly PartRotation[]): Float64Array {
  const triangleCount = triangles.length / 3;
  const pivots = new Float64Array(2 * rotations.length);
  for (let j = 0; j < rotations.length; j++) {
    pivots[2 * j] = rotations[j].pivotX;
    pivots[2 * j + 1] = rotations[j].pivotY;
  }
  let current = vertices;
  const inside = new Uint8Array(triangleCount);
  for (let i = 0; i < rotations.length; i++) {
    const { region, angle } = rotations[i];
    const px = pivots[2 * i];
    const py = pivots[2 * i + 1];
    current = rotatePart(current, triangles, region, px, py, angle);
    markRegion(inside, region, triangleCount, 1);
    const cos = Math.cos(angle);
    const sin = Math.sin(angle);
    for (let j = i + 1; j < rotations.length; j++) {
      if (!isInside(inside, rotations[j].region)) continue;
      const dx = pivots[2 * j] - px;
      const dy = pivots[2 * j + 1] - py;
      pivots[2 * j] = px + cos * dx - sin * dy;
      pivots[2 * j + 1] = py + sin * dx + cos * dy;
    }
    markRegion(inside, region, triangleCount, 0);
  }
  return current === vertices ? Float64Array.from(vertices) : current;
}

function markRegion(flags: Uint8Array, region: Uint32Array, triangleCount: number, value: number): void {
  for (let k = 0; k < region.length; k++) {
    if (region[k] >= triangleCount) throw new HoneError('BAD_ARGUMENT', `region triangle ${region[k]} is not a triangle`);
    flags[region[k]] = value;
  }
}

/** True when every triangle of a non-empty `region` is flagged. */
function isInside(flags: Uint8Array, region: Uint32Array): boolean {
  if (region.length === 0) return false;
  for (let k = 0; k < region.length; k++) if (region[k] >= flags.length || !flags[region[k]]) return false;
  return true;
}
