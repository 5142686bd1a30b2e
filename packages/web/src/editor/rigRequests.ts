/** What the editor asks the pipeline for (a rig of a picture or a drawn outline, slit along the cuts) and how the answer is to replace the document. */
import type { PictureInfo, RigData, Snapshot } from '../model/types.ts';
import { cutArrays, withCut } from '../tools/cut/cutActions.ts';
import { applyPipelineSettings, type PipelineSettings } from '../project/projectExtras.ts';
import type { PipelineService } from './PipelineService.ts';
import type { Replacing } from './replacedSnapshot.ts';
import type { Restore } from './restoredSnapshot.ts';
import { pointsBounds } from '../../../core/src/math/pointsBounds.ts';

/** Size of the canvas an outline is drawn on when there is no picture yet. */
const defaultCanvas = { width: 1024, height: 768 };

/** A rig asked of the pipeline, and how it is to replace the document when it comes. */
export interface RigJob extends Replacing {
  readonly request: Promise<RigData>;
}

/** Opens a picture registered with the pipeline under `picture.id`, at `detail`, with a project's `restore`. */
export function pictureJob(pipeline: PipelineService, picture: PictureInfo, detail: number, restore: Restore | undefined): RigJob {
  const request = pipeline.rigForPicture(picture.id, detail, cutArrays(restore?.cuts));
  return { label: `opened ${picture.name}`, picture, detail, request, restore, keepEdits: false };
}

/**
 * Runs `open` with a project's pipeline switches (Holes, Inner lines, Pieces, specks) set first; puts the old
 * switches back when it does not open and `failed()` says an error was reported.
 */
export function openWithSettings(pipeline: PipelineService, settings: Partial<PipelineSettings> | undefined, open: () => Promise<boolean>, failed: () => boolean): Promise<boolean> {
  const settingsBefore = settings ? applyPipelineSettings(pipeline, settings) : null;
  const opened = open();
  if (!settingsBefore) return opened;
  return opened.then((ok) => {
    if (!ok && failed()) applyPipelineSettings(pipeline, settingsBefore);
    return ok;
  });
}

/** Builds a rig from a drawn outline (`[x0, y0, ...]`, image pixels) on the document's canvas, as picture `id`. */
export function strokeJob(pipeline: PipelineService, s: Snapshot, points: Float64Array, id: number): RigJob {
  const frame = strokeFrame(points, s.picture ?? defaultCanvas);
  const picture: PictureInfo = { id, name: 'drawn outline', width: frame.width, height: frame.height, kind: 'stroke', stroke: frame.points };
  return { label: 'drew an outline', picture, detail: s.detail, request: pipeline.rigForStroke(frame.points, frame.width, frame.height, s.detail), keepEdits: false };
}

/** Re-runs the pipeline on the document's picture at another detail, keeping its cuts and edits; null without a picture. */
export function detailJob(pipeline: PipelineService, s: Snapshot, detail: number): RigJob | null {
  const picture = s.picture;
  if (!picture) return null;
  const cuts = s.cuts;
  const request = rigRequest(pipeline, picture, detail, cuts);
  return { label: `detail ${Math.round(detail * 100)}%`, picture, detail, request, restore: cuts?.length ? { detail, cuts } : undefined, keepEdits: true };
}

/** Re-runs the pipeline with one more cut (`[x0, y0, ...]`, image pixels), keeping the edits; null without a picture. */
export function cutJob(pipeline: PipelineService, s: Snapshot, points: Float64Array): RigJob | null {
  const picture = s.picture;
  if (!picture) return null;
  const cuts = withCut(s.cuts, points);
  const request = rigRequest(pipeline, picture, s.detail, cuts);
  return { label: `cut ${cuts.length}`, picture, detail: s.detail, request, restore: { detail: s.detail, cuts }, keepEdits: true };
}

/** A rig of `picture` (its drawn outline when it has one) at `detail`, slit along `cuts`. */
function rigRequest(pipeline: PipelineService, picture: PictureInfo, detail: number, cuts: Snapshot['cuts']): Promise<RigData> {
  return picture.stroke
    ? pipeline.rigForStroke(picture.stroke, picture.width, picture.height, detail, cutArrays(cuts))
    : pipeline.rigForPicture(picture.id, detail, cutArrays(cuts));
}

/**
 * The canvas a drawn outline lives on: the current frame, grown (and the outline shifted right/down when
 * it reaches past the top or left edge) so that the whole outline and a margin fit inside it.
 */
export function strokeFrame(points: Float64Array, frame: { width: number; height: number }): { points: Float64Array; width: number; height: number } {
  const [minX, minY, maxX, maxY] = pointsBounds(points);
  if (!Number.isFinite(minX)) return { points, ...frame };
  const pad = Math.max(8, 0.05 * Math.max(maxX - minX, maxY - minY));
  const dx = minX < pad ? pad - minX : 0;
  const dy = minY < pad ? pad - minY : 0;
  const shifted = dx || dy ? points.map((v, i) => v + (i % 2 === 0 ? dx : dy)) : points;
  return { points: shifted, width: Math.ceil(Math.max(frame.width + dx, maxX + dx + pad)), height: Math.ceil(Math.max(frame.height + dy, maxY + dy + pad)) };
}
