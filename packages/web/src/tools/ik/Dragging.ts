import { solveIK } from '../../../../core/src/ik/solveIK.ts';
import type { SkeletonPose } from '../../../../core/src/hierarchy/poseSkeleton.ts';
import type { IKCommand } from '../../model/types.ts';
import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { ikIdle } from './Idle.ts';

/** Pointer travel (image pixels) below which a press and release is a click: it selects the joint. */
const clickTravel = 2;
/** CCD sweeps per frame: each frame starts from the last one's answer, so a few suffice while dragging. */
const sweepsPerFrame = 40;

/**
 * IK tool, dragging a joint: the chain back to the nearest branch point follows the pointer (core's CCD
 * `solveIK`, within the document's joint limits); release commits the chain's new local angles.
 */
export function dragging(ctx: ToolContext, joint: number, start: ImagePoint): ToolState | null {
  const d = ctx.deformation();
  const rig = ctx.rig();
  const pose = ctx.pose();
  if (!d || !rig || !pose) return null;
  const at = ctx.jointAt(joint);
  // Keep the grab offset, so the joint does not jump to the pointer.
  const offset = { x: at.x - start.x, y: at.y - start.y };
  let last: SkeletonPose = pose;
  let draft: IKCommand | null = null;
  ctx.selectJoint(joint);
  const follow = (c: ToolContext, p: ImagePoint, iterations: number): void => {
    const tx = p.x + offset.x;
    const ty = p.y + offset.y;
    const result = solveIK(d.hierarchy, rig.skeleton.joints, last, joint, tx, ty, { limits: c.limits(), iterations, tolerance: 0.1 });
    last = result.pose;
    const bones = result.chain;
    draft = { type: 'ik', endJoint: joint, bones, angles: Float64Array.from(bones, (k) => result.pose.angles[k]), target: [tx, ty] };
    c.setDraft(draft);
  };
  const state: ToolState = {
    name: 'ik.dragging',
    pointerMove(c: ToolContext, p: ImagePoint): ToolState {
      if (draft || Math.hypot(p.x - start.x, p.y - start.y) >= clickTravel) follow(c, p, sweepsPerFrame);
      return state;
    },
    pointerUp(c: ToolContext, p: ImagePoint): ToolState {
      const moved = draft !== null || Math.hypot(p.x - start.x, p.y - start.y) >= clickTravel;
      if (moved) follow(c, p, 200);
      c.setDraft(null);
      if (moved && draft) c.commit(draft);
      return ikIdle;
    },
    cancel(c: ToolContext): ToolState {
      c.setDraft(null);
      return ikIdle;
    },
  };
  return state;
}
