import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { pressing } from './Dragging.ts';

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
  let best = -1;
  let bestDistance = Infinity;
  for (let i = 0; i < v.length >> 1; i++) {
    const distance = (v[2 * i] - p.x) ** 2 + (v[2 * i + 1] - p.y) ** 2;
    if (distance < bestDistance) {
      bestDistance = distance;
      best = i;
    }
  }
  return best >= 0 && Math.sqrt(bestDistance) <= Math.max(ctx.grabRadius(), 1.5 * d.mesh.spacing) ? best : null;
}
