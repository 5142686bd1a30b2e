import type { Rig } from '../../../core/src/pipeline/buildRig.ts';
import { mergePieces } from '../../../core/src/pieces/mergePieces.ts';
import type { RigData } from '../model/types.ts';
import { layoutOf } from '../model/pieces.ts';

/**
 * The editor's rig of a core rig: with several pieces, every piece merged into one mesh and skeleton (the page
 * has one rig) with their layout kept; `scale` maps a core rig to full-resolution `RigData` (`scaleRig`).
 */
export function piecesRigData(rig: Rig, scale: (rig: Rig) => RigData): RigData {
  if (rig.pieces.length <= 1) return scale(rig);
  const merged = mergePieces(rig.pieces);
  const data = scale({ ...rig, mesh: merged.mesh, axis: merged.axis, skeleton: merged.skeleton });
  return { ...data, pieces: layoutOf(merged) };
}

/** The outer polygons of the pieces after the main one (what lies behind them is filled too). */
export function otherPolygons(rig: Rig): Float64Array[] {
  return rig.pieces.slice(1).map((p) => p.polygon.points);
}
