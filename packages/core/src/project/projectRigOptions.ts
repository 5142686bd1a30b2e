import type { RigOptions } from '../pipeline/buildRig.ts';
import type { Project } from './projectSchema.ts';

/**
 * The pipeline options a project's rig is rebuilt with: detail, bend joints, the holes / open-contacts / inner-lines /
 * pieces switches (absent: holes and open contacts off — files written before each switch existed were built
 * without — inner lines on, main piece only; the editor records the switches it builds with) and the cut strokes.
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
    openContacts: rig.openContacts ?? false,
    innerLines: rig.innerLines ?? true,
    ...(cuts.length > 0 ? { cuts } : {}),
    ...(pieces && rig.pieces ? { pieces: true, minPieceArea: rig.minPieceArea ?? 0.02 } : {}),
  };
}
