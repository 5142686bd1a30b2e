// A painted figure with a hat floating above its head and a speck in a corner (three pieces, the speck under 2 %),
// and the steps the pieces tests take on it.
import type { Editor } from '../../src/editor/Editor.ts';
import type { PipelineService } from '../../src/editor/PipelineService.ts';
import { toEditorError } from '../../src/editor/PipelineService.ts';
import type { RigData } from '../../src/model/types.ts';
import { scaleRig } from '../../src/worker/scaleRig.ts';
import { piecesRigData } from '../../src/worker/piecesRig.ts';
import { buildRig, type RigOptions } from '../../../core/src/pipeline/buildRig.ts';
import { paintShapes, type Capsule } from '../../../core/test/helpers/paintShapes.ts';

const figure: Capsule[] = [
  [120, 90, 120, 200, 22], [120, 70, 120, 70, 26], [120, 130, 60, 180, 9], [120, 130, 180, 180, 9],
  [120, 200, 95, 285, 10], [120, 200, 145, 285, 10],
];
/** The figure, the hat (a capsule over the head) and the speck, 240 × 300 pixels. */
export const hatPicture = paintShapes({ width: 240, height: 300, capsules: [...figure, [95, 28, 145, 28, 10], [20, 20, 20, 20, 2]] });
/** A point on the head (image pixels). */
export const HEAD = { x: 120, y: 60 };
/** A point on the hat's right half (image pixels). */
export const HAT = { x: 138, y: 28 };

/** Posed CDT vertices of piece p, `[x0, y0, ...]`. */
export function pieceVertices(ed: Editor, p: number): Float64Array {
  const layout = ed.current.rig!.pieces!;
  return ed.posed()!.vertices.slice(2 * layout.vertexStarts[p], 2 * layout.vertexStarts[p + 1]);
}

/** The largest distance a point moved between two `[x0, y0, ...]` lists of the same length. */
export function largestMove(a: Float64Array, b: Float64Array): number {
  let most = 0;
  for (let i = 0; i < a.length; i += 2) most = Math.max(most, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1]));
  return most;
}

/** A Pose-tool drag: press at `at`, swing the pointer round the pivot by about `degrees`, release. */
export function turn(ed: Editor, at: { x: number; y: number }, degrees: number): void {
  ed.pointerMove(at);
  const part = ed.hover!;
  const j = ed.posed()!.joints;
  const px = j[2 * part.pivotJoint], py = j[2 * part.pivotJoint + 1];
  ed.pointerDown(at);
  const a = (degrees * Math.PI) / 180;
  const to = { x: px + Math.cos(a) * (at.x - px) - Math.sin(a) * (at.y - py), y: py + Math.sin(a) * (at.x - px) + Math.cos(a) * (at.y - py) };
  ed.pointerMove({ x: (at.x + to.x) / 2, y: (at.y + to.y) / 2 });
  ed.pointerMove(to);
  ed.pointerUp(to);
}

/**
 * The worker's pipeline in-process on the hat picture: `state` holds the page's switches (as `WorkerPipeline`
 * has them) and `options` turns them, the detail and the cuts into the rig options of each request.
 */
export function hatPipeline<S extends object>(state: S, options: (detail: number, cuts: readonly Float64Array[]) => RigOptions): PipelineService & S {
  return Object.assign(state, {
    rigForPicture(_id: number, detail: number, cuts?: readonly Float64Array[]): Promise<RigData> {
      try {
        const rig = buildRig(hatPicture, options(detail, cuts ?? []));
        return Promise.resolve(piecesRigData(rig, (r) => scaleRig(r, hatPicture.width, hatPicture.height, [255, 255, 255])));
      } catch (e) {
        return Promise.reject(toEditorError(e));
      }
    },
    rigForStroke(): Promise<RigData> {
      return Promise.reject({ code: 'INTERNAL', message: 'not used' });
    },
  });
}
