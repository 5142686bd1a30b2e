import type { Animation } from '../animate/Animation.ts';
import { HoneError } from '../errors.ts';
import { bytesToBase64 } from './bytesToBase64.ts';
import { pngSize } from './pngSize.ts';
import { projectVersion, type Project } from './projectSchema.ts';

/** What a new project holds. */
export interface ProjectContents {
  /** The picture as PNG bytes. */
  readonly png: Uint8Array;
  /** Pipeline settings (defaults: detail 0.5, bend joints on, automatic root). */
  readonly detail?: number;
  readonly bendJoints?: boolean;
  readonly root?: number | null;
  readonly animation?: Animation | null;
  readonly poses?: Project['poses'];
}

/**
 * Makes a project (current version) from a PNG picture, settings, poses and an animation.
 * @param contents The picture's PNG bytes and the rest.
 * @returns Plain data; write it with `serializeProject`.
 * @throws HoneError `NOT_A_PICTURE` when the bytes are not a PNG.
 * @example serializeProject(createProject({ png, animation: motion.animation }))
 */
export function createProject(contents: ProjectContents): Project {
  const size = pngSize(contents.png);
  if (!size) throw new HoneError('NOT_A_PICTURE', 'a project holds a PNG picture');
  return {
    format: 'hone-project',
    version: projectVersion,
    app: 'hone 0.1.0',
    picture: { mediaType: 'image/png', width: size.width, height: size.height, data: bytesToBase64(contents.png) },
    rig: { detail: contents.detail ?? 0.5, bendJoints: contents.bendJoints ?? true, root: contents.root ?? null },
    skeletonEdits: [],
    poses: contents.poses ? contents.poses.map((p) => ({ name: p.name, angles: [...p.angles], root: [...p.root] })) : [],
    animation: contents.animation ? structuredClone(contents.animation) as Project['animation'] : null,
  };
}
