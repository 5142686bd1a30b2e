import type { RigData } from '../../model/types.ts';
import type { View } from '../../render/view.ts';
import { palette } from '../../render/drawOverlay.ts';
import type { SkeletonDraft } from './SkeletonContext.ts';

/**
 * Draws a joint being dragged in the Skeleton tool: its bones, dashed, from their other joints (rest
 * skeleton, image pixels) to where the joint would go, and the joint itself. Over the overlay, not clearing it.
 */
export function drawSkeletonDraft(g: CanvasRenderingContext2D, view: View, dpr: number, rig: RigData, draft: SkeletonDraft): void {
  const { bones, joints } = rig.skeleton;
  const px = 1 / view.scale;
  g.save();
  g.setTransform(dpr * view.scale, 0, 0, dpr * view.scale, dpr * view.ox, dpr * view.oy);
  g.beginPath();
  for (let k = 0; k < bones.length; k += 2) {
    const other = bones[k] === draft.joint ? bones[k + 1] : bones[k + 1] === draft.joint ? bones[k] : -1;
    if (other < 0) continue;
    g.moveTo(joints[2 * other], joints[2 * other + 1]);
    g.lineTo(draft.x, draft.y);
  }
  g.setLineDash([6 * px, 4 * px]);
  g.strokeStyle = palette.handle;
  g.lineWidth = 2.5 * px;
  g.stroke();
  g.setLineDash([]);
  g.beginPath();
  g.arc(draft.x, draft.y, 7 * px, 0, 2 * Math.PI);
  g.fillStyle = palette.handle;
  g.fill();
  g.strokeStyle = '#fff';
  g.lineWidth = 1.5 * px;
  g.stroke();
  g.restore();
}
