/**
 * What a project keeps besides the document's snapshot: the pipeline switches (Holes, open contacts, Inner lines, Pieces, specks),
 * the pieces' attachments and the depth order of cut parts the user changed, mapped between the editor's forms
 * (merged-rig ids, per-triangle layers) and the file's (per-piece ids as in the rig JSON, points in image pixels).
 */
import type { Project } from '../../../core/src/project/projectSchema.ts';
import type { PipelineService } from '../editor/PipelineService.ts';
import type { RigData } from '../model/types.ts';
import { attachedRig } from '../model/pieces.ts';
import { triangleAt } from '../model/barycentric.ts';
import { defaultLayers } from '../tools/cut/cutActions.ts';

/** The pipeline switches a rig is built with (the page's checkboxes; core's `RigOptions` of the same names). */
export interface PipelineSettings {
  readonly holes: boolean;
  readonly openContacts: boolean;
  readonly innerLines: boolean;
  readonly pieces: boolean;
  readonly minPieceArea: number;
}

/** A piece hung on a bone of another piece, as the file holds it (the rig JSON's `attachments`). */
export type SavedAttachment = NonNullable<Project['attachments']>[number];

/** A changed part depth as the file holds it: a point inside a contour-CDT triangle (image pixels) and its layer. */
export type SavedLayer = [number, number, number];

/** The switches of a project's rig settings, absent ones at the pipeline's defaults. */
export function settingsOfProject(rig: Project['rig']): PipelineSettings {
  return { holes: rig.holes ?? false, openContacts: rig.openContacts ?? false, innerLines: rig.innerLines ?? true, pieces: rig.pieces ?? false, minPieceArea: rig.minPieceArea ?? 0.02 };
}

/** The switches a pipeline uses now (the worker's pipeline has them as fields); only those it has. */
export function pipelineSettingsOf(pipeline: PipelineService): Partial<PipelineSettings> {
  const p = pipeline as PipelineService & Partial<PipelineSettings>;
  const out: { -readonly [K in keyof PipelineSettings]?: PipelineSettings[K] } = {};
  if (typeof p.holes === 'boolean') out.holes = p.holes;
  if (typeof p.openContacts === 'boolean') out.openContacts = p.openContacts;
  if (typeof p.innerLines === 'boolean') out.innerLines = p.innerLines;
  if (typeof p.pieces === 'boolean') out.pieces = p.pieces;
  if (typeof p.minPieceArea === 'number') out.minPieceArea = p.minPieceArea;
  return out;
}

/** Sets the switches on a pipeline (they apply from its next request); returns the ones it had, to put back. */
export function applyPipelineSettings(pipeline: PipelineService, settings: Partial<PipelineSettings>): Partial<PipelineSettings> {
  const before = pipelineSettingsOf(pipeline);
  Object.assign(pipeline, settings);
  return before;
}

/** The rig's attachments in the file's form (per-piece bone ids); none for a rig without pieces. */
export function attachmentsOf(rig: RigData | null | undefined): SavedAttachment[] {
  const layout = rig?.pieces;
  if (!layout) return [];
  const pieces = layout.jointStarts.length - 1;
  const out: SavedAttachment[] = [];
  for (const link of layout.links) {
    let target = 0;
    while (target < pieces && link.bone >= layout.boneStarts[target + 1]) target++;
    // A link hung on another link has no bone of a piece to name: it cannot be saved (the editor never makes one).
    if (target >= pieces) continue;
    out.push({ piece: link.piece, target, bone: link.bone - layout.boneStarts[target], anchor: [link.x, link.y] });
  }
  return out;
}

/**
 * The rig with the attachments made: each on its bone when that bone still passes through its anchor (the same
 * pipeline run), else on the target piece's bone nearest the anchor (another detail level). Attachments whose
 * pieces are not in this rig are left out; `skipped` counts them.
 */
export function withAttachments(rig: RigData, attachments: readonly SavedAttachment[]): { rig: RigData; skipped: number } {
  let out = rig;
  let skipped = 0;
  for (const a of attachments) {
    const layout = out.pieces;
    const pieces = layout ? layout.jointStarts.length - 1 : 0;
    if (!layout || a.piece >= pieces || a.target >= pieces || a.piece === a.target) {
      skipped++;
      continue;
    }
    const from = layout.boneStarts[a.target], to = layout.boneStarts[a.target + 1];
    if (to <= from) {
      skipped++;
      continue;
    }
    const [x, y] = a.anchor;
    const j = out.skeleton.joints, b = out.skeleton.bones;
    const kept = from + a.bone < to && nearestOn(j, b, from + a.bone, x, y).distance <= 1;
    let bone = from + a.bone;
    if (!kept) {
      let best = Infinity;
      for (let k = from; k < to; k++) {
        const d = nearestOn(j, b, k, x, y).distance;
        if (d < best) (best = d), (bone = k);
      }
    }
    const anchor = kept ? [x, y] : nearestOn(j, b, bone, x, y).point;
    try {
      out = attachedRig({ ...out, pieces: layout }, a.piece, bone, anchor[0], anchor[1]);
    } catch {
      skipped++;
    }
  }
  return { rig: out, skipped };
}

/** The triangles whose layer is not their default, as `[x, y, layer]` at each triangle's centroid (image pixels). */
export function changedLayers(rig: RigData, layers: Int32Array | null | undefined): SavedLayer[] {
  if (!layers) return [];
  const base = defaultLayers(rig);
  if (base.length !== layers.length) return [];
  const { vertices, triangles } = rig.mesh;
  const out: SavedLayer[] = [];
  for (let t = 0; t < layers.length; t++) {
    if (layers[t] === base[t]) continue;
    let x = 0, y = 0;
    for (let k = 0; k < 3; k++) (x += vertices[2 * triangles[3 * t + k]]), (y += vertices[2 * triangles[3 * t + k] + 1]);
    out.push([x / 3, y / 3, layers[t]]);
  }
  return out;
}

/** The rig's default layers with the saved ones put back on the triangles that hold their points (others ignored). */
export function restoredLayers(rig: RigData, saved: readonly SavedLayer[]): Int32Array {
  const layers = defaultLayers(rig);
  for (const [x, y, layer] of saved) {
    const t = triangleAt(rig.mesh, rig.mesh.vertices, x, y);
    if (t >= 0) layers[t] = layer;
  }
  return layers;
}

/** The point of bone k (rest) nearest (x, y), and how far it is. */
function nearestOn(joints: Float64Array, bones: Uint32Array, k: number, x: number, y: number): { point: [number, number]; distance: number } {
  const ax = joints[2 * bones[2 * k]], ay = joints[2 * bones[2 * k] + 1];
  const ex = joints[2 * bones[2 * k + 1]] - ax, ey = joints[2 * bones[2 * k + 1] + 1] - ay;
  const ll = ex * ex + ey * ey;
  const s = ll > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / ll)) : 0;
  const point: [number, number] = [ax + s * ex, ay + s * ey];
  return { point, distance: Math.hypot(point[0] - x, point[1] - y) };
}
