import { HoneError } from '../errors.ts';
import { projectVersion } from './projectSchema.ts';
import { base64ToBytes } from './base64ToBytes.ts';
import { pngSize } from './pngSize.ts';

/** One step: a project of version `from` to version `from + 1`, as plain JSON values. */
type Migration = (value: Record<string, unknown>) => Record<string, unknown>;

/**
 * Migrations by the version they start from. Version 0 was the draft format before the first release:
 * `{"hone": "project", "version": 0, "image": "data:image/png;base64,...", "settings": {"detail", "bends"},
 * "timeline": Animation | null}` (no picture size, no poses, no skeleton edits).
 */
const migrations: Record<number, Migration> = {
  0: (v) => {
    const settings = (v.settings ?? {}) as { detail?: unknown; bends?: unknown };
    const image = typeof v.image === 'string' ? v.image : '';
    const size = pngSize(base64ToBytes(image));
    if (!size) throw new HoneError('NOT_A_PROJECT', 'damaged: the version 0 project\'s "image" is not a PNG data URL');
    return {
      format: 'hone-project',
      version: 1,
      picture: { mediaType: 'image/png', ...size, data: image.slice(image.indexOf(',') + 1) },
      rig: { detail: settings.detail ?? 0.5, bendJoints: settings.bends ?? true, root: null },
      skeletonEdits: [],
      poses: [],
      animation: v.timeline ?? null,
    };
  },
  // Version 2 added joint limits, ARAP pins (and pin anchors in the animation), cut strokes, and typed skeleton
  // edits, then (before its release) the holes / inner-lines / pieces switches, piece attachments and changed part
  // depths, all optional: a version 1 file is a version 2 file without them. Version 1 wrote `skeletonEdits: []`.
  1: (v) => ({ ...v, version: 2 }),
};

/**
 * Brings a parsed project file of any known version up to the current one, step by step (0 → 1 → 2 ...).
 * Only the shape is migrated; `parseProject` validates the result against the current schema.
 * @param value The parsed JSON.
 * @returns A plain object in the current version's shape (a new object; `value` is not modified).
 * @throws HoneError `NOT_A_PROJECT` for a value that is no Hone project, or one from a newer Hone.
 * @example migrateProject(JSON.parse(text)).version === projectVersion
 */
export function migrateProject(value: unknown): Record<string, unknown> {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) throw new HoneError('NOT_A_PROJECT', 'not a Hone project (not a JSON object)');
  let project = { ...(value as Record<string, unknown>) };
  const isDraft = project.hone === 'project' && project.version === 0;
  if (project.format !== 'hone-project' && !isDraft) throw new HoneError('NOT_A_PROJECT', 'not a Hone project (no "format": "hone-project")');
  const stated = project.version;
  if (typeof stated !== 'number' || !Number.isInteger(stated) || stated < 0) throw new HoneError('NOT_A_PROJECT', `damaged: version ${JSON.stringify(stated)} is not a whole number`);
  let version: number = stated;
  if (version > projectVersion) throw new HoneError('NOT_A_PROJECT', `made by a newer Hone (project version ${version}; this one reads up to ${projectVersion})`);
  while (version < projectVersion) {
    project = migrations[version](project);
    version = project.version as number;
  }
  return project;
}
