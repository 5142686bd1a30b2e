import type { PickedPart } from '../../../../core/src/types.ts';
import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { hovering } from './Hovering.ts';

/** Below this (radians) a press and release is a click, not a rotation, and commits nothing. */
const minAngle = 1e-4;

/**
 * Pose tool, dragging: the part turns about its pivot by the change of the pointer's angle around it
 * (atan2 difference, unwrapped so that going round more than half a turn keeps following).
 */
export function rotating(ctx: ToolContext, part: PickedPart, start: ImagePoint): ToolState {
  const pivot = ctx.jointAt(part.pivotJoint);
  ctx.setPreview({ part, angle: 0 });
  return step(part, pivot, Math.atan2(start.y - pivot.y, start.x - pivot.x), 0);
}

function step(part: PickedPart, pivot: ImagePoint, lastAtan: number, angle: number): ToolState {
  return {
    name: 'pose.rotating',
    pointerMove(ctx: ToolContext, p: ImagePoint): ToolState {
      const a = Math.atan2(p.y - pivot.y, p.x - pivot.x);
      const next = angle + wrap(a - lastAtan);
      ctx.setPreview({ part, angle: next });
      return step(part, pivot, a, next);
    },
    pointerUp(ctx: ToolContext, p: ImagePoint): ToolState {
      const a = Math.atan2(p.y - pivot.y, p.x - pivot.x);
      const final = angle + wrap(a - lastAtan);
      ctx.setPreview(null);
      if (Math.abs(final) > minAngle) {
        ctx.commit({ type: 'rotate', bone: part.bone, pivotJoint: part.pivotJoint, tipJoint: part.tipJoint, region: part.triangles, angle: final });
      } else ctx.selectJoint(ctx.jointNear(p)); // a click: select the joint under it for the side panel
      const next = ctx.pickAt(p);
      ctx.setHover(next);
      return next ? hovering(next) : hovering(part);
    },
    cancel(ctx: ToolContext): ToolState {
      ctx.setPreview(null);
      ctx.setHover(part);
      return hovering(part);
    },
  };
}

/** An angle difference brought into (-π, π]. */
function wrap(d: number): number {
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d <= -Math.PI) d += 2 * Math.PI;
  return d;
}
