import { precomputeArap } from '../../../../core/src/arap/precomputeArap.ts';
import { solveArap } from '../../../../core/src/arap/solveArap.ts';
import type { ArapPrecomputation } from '../../../../core/src/arap/ArapPrecomputation.ts';
import { precomputeUntangling, untangleTriangles } from '../../../../core/src/skin/untangleTriangles.ts';
import { arapOrderingOf } from '../../model/arapOrdering.ts';
import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { arapIdle } from './Idle.ts';

/** Pointer travel (image pixels) below which a press and release is a click: it toggles a pin. */
const clickTravel = 3;

/**
 * ARAP tool, pressed on a vertex: the system for the pins plus this handle is built and factored now (core's
 * `precomputeArap`, on the shape as shown, which is ARAP's rest, in the mesh's elimination order kept from the first
 * press, `arapOrderingOf`); every move then solves one frame
 * (`solveArap`), the pins held where they are shown and the handle at the pointer, and unfolds what it folded
 * where the other vertices can (`untangleTriangles`, orientations from the mesh at rest). Release commits the shape.
 */
export function pressing(ctx: ToolContext, handle: number, start: ImagePoint): ToolState {
  const d = ctx.deformation();
  const shown = ctx.shown();
  if (!d || !shown) return arapIdle;
  const rest = Float64Array.from(shown.deformed);
  const pins = Array.from(ctx.pins()).filter((v) => v !== handle && v < rest.length >> 1);
  pins.push(handle);
  let pre: ArapPrecomputation | null = null;
  try {
    const ordering = arapOrderingOf(d.mesh.triangles, rest.length >> 1);
    pre = precomputeArap({ vertices: rest, triangles: d.mesh.triangles, neighbors: d.mesh.neighbors }, Int32Array.from(pins), ordering);
  } catch (e) {
    ctx.notify(`ARAP cannot hold these pins: ${(e as Error).message}`);
  }
  const movable = new Uint8Array(rest.length >> 1).fill(1);
  for (const v of pins) movable[v] = 0;
  const untangling = precomputeUntangling(d.mesh.triangles, d.mesh.vertices, movable);
  const targets = new Float64Array(2 * pins.length);
  for (let k = 0; k < pins.length; k++) {
    targets[2 * k] = rest[2 * pins[k]];
    targets[2 * k + 1] = rest[2 * pins[k] + 1];
  }
  const last = 2 * (pins.length - 1);
  const offset = { x: rest[2 * handle] - start.x, y: rest[2 * handle + 1] - start.y };
  let shape: Float64Array | null = null;
  ctx.setHandle(handle);
  const follow = (c: ToolContext, p: ImagePoint): void => {
    if (!pre) return;
    targets[last] = p.x + offset.x;
    targets[last + 1] = p.y + offset.y;
    shape = solveArap(pre, targets, shape ?? undefined);
    untangleTriangles(untangling, shape);
    c.setDraft({ type: 'arap', shape });
  };
  const state: ToolState = {
    name: 'arap.dragging',
    pointerMove(c: ToolContext, p: ImagePoint): ToolState {
      if (shape || Math.hypot(p.x - start.x, p.y - start.y) >= clickTravel) follow(c, p);
      return state;
    },
    pointerUp(c: ToolContext, p: ImagePoint): ToolState {
      const moved = shape !== null || Math.hypot(p.x - start.x, p.y - start.y) >= clickTravel;
      c.setHandle(null);
      c.setDraft(null);
      if (!moved) c.togglePin(handle);
      else if (pre) {
        follow(c, p);
        c.setDraft(null);
        c.commit({ type: 'arap', shape: Float64Array.from(shape!), handle });
      }
      return arapIdle;
    },
    cancel(c: ToolContext): ToolState {
      c.setHandle(null);
      c.setDraft(null);
      return arapIdle;
    },
  };
  return state;
}
