import type { RigOptions } from '../pipeline/buildRig.ts';
import type { Project } from './projectSchema.ts';

/**
 * The pipeline options a project's rig is rebuilt with: detail, bend joints, the holes / inner-lines / pieces switches
 * (absent: holes off — files written before the switch existed were built without holes — inner lines on, main piece
 * only; new projects always record the holes switch) and the cut strokes.
 * @param project A parsed project (`parseProject`).
 * @param pieces Whether to keep the Pieces switch (false for callers that pose the main piece only). Default true.
 * @returns `RigOptions` for `buildRig(projectPicture(project), ...)`; cuts as `[x0, y0, ...]` image pixels each. Never throws.
 * @example const rig = buildRig(projectPicture(project), projectRigOptions(project))
 */
export function projectRigOptions(project: Project, pieces = true): RigOptions {
  const { rig } = project;
  const cuts = (project.cuts ?? []).map((line) => Float64Array.from(line.flat()));
  return {
    detail: rig.detail,
    skeleton: { bendJoints: rig.bendJoints },
    holes: rig.holes ?? false,
    innerLines: rig.innerLines ?? true,
    ...(cuts.length > 0 ? { cuts } : {}),
    ...(pieces && rig.pieces ? { pieces: true, minPieceArea: rig.minPieceArea ?? 0.02 } : {}),
  };
}
