import {
  buildRig,
  createMotion,
  motionNames,
  type MotionName,
  buildBoneHierarchy,
  createProject,
  serializeProject,
  encodePng,
  parseProject,
  projectPicture,
  type Project,
} from '@hone/core';
import { parseFlags } from '../args.ts';
import { decodePicture, readBytes } from '../io/readPicture.ts';
import { writeFileAtomic } from '../io/writeFileAtomic.ts';
import { CliError, aboutFile, type Output } from '../output.ts';
import { cutFlags, rigFlags, rigOptionsFrom, withCutFlags } from './rigOptions.ts';
import { projectRigOptions } from '../../../core/src/project/projectRigOptions.ts';

/** The switches `project` records: `--pieces`, `--min-piece-area F` (with the rig flags and the cut flags). */
const projectFlags = { pieces: { type: 'boolean' }, 'min-piece-area': { type: 'string' } } as const;

/** Parsed flags of `project`. */
interface ProjectFlagValues {
  detail?: string;
  'no-bends'?: boolean;
  holes?: boolean;
  'no-holes'?: boolean;
  'open-contacts'?: boolean;
  'no-open-contacts'?: boolean;
  pieces?: boolean;
  'min-piece-area'?: string;
  cuts?: string;
  'no-inner-lines'?: boolean;
}

/**
 * `hone project <picture|project> -o char.hone.json [--motion M] [--detail D] [--no-bends] [--holes|--no-holes]
 * [--pieces [--min-piece-area F]] [--cuts cuts.json] [--no-inner-lines]`: a new project file from a picture, or a
 * project opened and saved again (migrated to the current version, every field kept: poses, animation, joint limits,
 * pins, cuts, skeleton edits, the holes / inner-lines / pieces switches, attachments, part depths), with the flags
 * given applied (a motion is made on the rig the project's settings build).
 */
export async function runProject(args: string[], _out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, { output: { type: 'string', short: 'o' }, motion: { type: 'string' }, ...rigFlags, ...projectFlags, ...cutFlags });
  if (positionals.length !== 1) throw new CliError('', 'project takes one picture or project: hone project <picture|project.hone.json> -o char.hone.json');
  if (!values.output) throw new CliError('', 'project needs -o char.hone.json');
  const motion = values.motion as MotionName | undefined;
  if (motion !== undefined && !motionNames.includes(motion)) throw new CliError('', `--motion must be one of ${motionNames.join(', ')}`);
  const options = rigOptionsFrom(values);
  const path = positionals[0];
  const cuts = await cutsOf(values);
  const text = await aboutFile(path, async () => {
    const bytes = await readBytes(path);
    if (isProjectFile(path, bytes)) return serializeProject(resaved(parseProject(new TextDecoder().decode(bytes)), values, motion, cuts));
    const picture = await decodePicture(bytes);
    // Stored as an 8-bit RGBA PNG whatever came in, so every reader (core's pure decoder too) opens it.
    const png = encodePng(picture);
    const project = createProject({ png, detail: options.detail, bendJoints: options.skeleton?.bendJoints ?? true, ...switchesOf(values), ...(cuts ? { cuts } : {}) });
    return serializeProject(motion ? withMotion(project, motion) : project);
  });
  await writeFileAtomic(values.output, text);
}

/** A project file by name (.json) or content (starts with `{`). */
function isProjectFile(path: string, bytes: Uint8Array): boolean {
  let i = 0;
  while (i < bytes.length && bytes[i] <= 0x20) i++;
  return path.toLowerCase().endsWith('.json') || bytes[i] === 0x7b;
}

/** The project with the flags given applied; everything else as it was read. */
function resaved(project: Project, values: ProjectFlagValues, motion: MotionName | undefined, cuts: Project['cuts']): Project {
  const options = rigOptionsFrom(values);
  const rig = {
    ...project.rig,
    ...(values.detail !== undefined ? { detail: options.detail ?? project.rig.detail } : {}),
    ...(values['no-bends'] ? { bendJoints: false } : {}),
    ...switchesOf(values),
  };
  const changed: Project = { ...project, rig, ...(cuts ? { cuts } : {}) };
  return motion ? withMotion(changed, motion) : changed;
}

/** The project with a motion preset made on the rig its settings build (switches, cuts; the main piece's skeleton). */
function withMotion(project: Project, motion: MotionName): Project {
  const { skeleton } = buildRig(projectPicture(project), projectRigOptions(project, false));
  const hierarchy = buildBoneHierarchy(skeleton, project.rig.root ?? undefined);
  return { ...project, animation: createMotion(motion, skeleton, hierarchy).animation as Project['animation'] };
}

/** The switches given as flags (those not given are left out, so a re-save keeps the project's own). */
function switchesOf(values: ProjectFlagValues): Partial<Pick<Project['rig'], 'holes' | 'openContacts' | 'innerLines' | 'pieces' | 'minPieceArea'>> {
  const options = rigOptionsFrom(values);
  return {
    ...(values.holes ? { holes: true } : values['no-holes'] ? { holes: false } : {}),
    ...(values['open-contacts'] ? { openContacts: true } : values['no-open-contacts'] ? { openContacts: false } : {}),
    ...(values['no-inner-lines'] ? { innerLines: false } : {}),
    ...(values.pieces ? { pieces: true, minPieceArea: options.minPieceArea ?? 0.02 } : {}),
  };
}

/** The cut strokes of `--cuts cuts.json` as the project holds them, or undefined without the flag. */
async function cutsOf(values: ProjectFlagValues): Promise<Project['cuts']> {
  if (values.cuts === undefined) return undefined;
  const { cuts } = await withCutFlags({}, values);
  return (cuts ?? []).map((line) => Array.from({ length: line.length >> 1 }, (_, i) => [line[2 * i], line[2 * i + 1]] as [number, number]));
}
