import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { pressing } from './Dragging.ts';
import { nearestVertex as nearestOf } from '../../../../core/src/math/nearestVertex.ts';

/** ARAP tool, waiting: a click places or removes a pin; a press and drag pulls the nearest mesh vertex. */
export const arapIdle: ToolState = {
  name: 'arap.idle',
  pointerDown(ctx: ToolContext, p: ImagePoint): ToolState {
    const vertex = nearestVertex(ctx, p);
    if (vertex === null) return arapIdle;
    return pressing(ctx, vertex, p);
  },
};

/** The shown deformation vertex nearest to p, if within the grab radius or a mesh spacing of it; else null. */
export function nearestVertex(ctx: ToolContext, p: ImagePoint): number | null {
  const shown = ctx.shown();
  const d = ctx.deformation();
  if (!shown || !d) return null;
  const v = shown.deformed;
  const best = nearestOf(v, p.x, p.y);
  const bestDistance = best >= 0 ? (v[2 * best] - p.x) ** 2 + (v[2 * best + 1] - p.y) ** 2 : Infinity;
  return best >= 0 && Math.sqrt(bestDistance) <= Math.max(ctx.grabRadius(), 1.5 * d.mesh.spacing) ? best : null;
}
