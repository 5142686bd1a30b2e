import { rm } from 'node:fs/promises';
import { basename, dirname, extname, join } from 'node:path';
import {
  buildRig,
  isHoneError,
  type Picture,
  type Rig,
  type Animation,
  createMotion,
  motionNames,
  type MotionName,
  buildBoneHierarchy,
  chooseDeformation,
  cutoutTexture,
  fitLayout,
  renderFrame,
  type Background,
  encodeGif,
  encodeApng,
  encodePng,
  encodePngSequence,
  encodeSpriteSheet,
  encodeGlb,
  parseProject,
  projectPicture,
} from '@hone/core';
import { parseFlags, parseNumber } from '../args.ts';
import { readBytes, decodePicture } from '../io/readPicture.ts';
import { writeFileAtomic } from '../io/writeFileAtomic.ts';
import { CliError, aboutFile, type Output } from '../output.ts';
import { rigFlags, rigOptionsFrom } from './rigOptions.ts';
import { projectRigOptions } from '../../../core/src/project/projectRigOptions.ts';

const formats = ['gif', 'apng', 'png-sequence', 'spritesheet', 'gltf'] as const;
type Format = (typeof formats)[number];

/**
 * `hone export <picture-or-project> --format F [--motion M] [--fps N] [--duration S] [--size WxH]
 * [--background #rrggbb|transparent] -o OUT`: renders a motion preset (or the project's animation) and
 * writes it. Progress on stderr when it is a terminal; Ctrl+C stops, writes nothing and exits 130.
 */
export async function runExport(args: string[], out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, {
    format: { type: 'string' },
    motion: { type: 'string' },
    fps: { type: 'string' },
    duration: { type: 'string' },
    size: { type: 'string' },
    background: { type: 'string' },
    deformation: { type: 'string' },
    output: { type: 'string', short: 'o' },
    ...rigFlags,
  });
  if (positionals.length !== 1) throw new CliError('', 'export takes one picture or project: hone export <picture|project.hone.json> --format gif -o out.gif');
  const format = values.format as Format;
  if (!formats.includes(format)) throw new CliError('', `--format must be one of ${formats.join(', ')}`);
  if (!values.output) throw new CliError('', 'export needs -o OUT');
  const motion = values.motion as MotionName | undefined;
  if (motion !== undefined && !motionNames.includes(motion)) throw new CliError('', `--motion must be one of ${motionNames.join(', ')}`);
  const deformation = values.deformation ?? 'auto';
  if (!['auto', 'smooth', 'rigid', 'jointed'].includes(deformation)) throw new CliError('', '--deformation must be auto, smooth, rigid or jointed');
  // A glTF skin holds blend weights, which the jointed seams (solved each frame) are not.
  if (format === 'gltf' && deformation === 'jointed') throw new CliError('', '--deformation jointed cannot be stored in a glTF skin (its seams are solved each frame): use auto, smooth or rigid');
  const path = positionals[0];
  // Ctrl+C from here on: posing every frame (`chooseDeformation`) runs without yielding, so a press during it is
  // seen once it ends, and the export stops before rendering.
  let cancelled = false;
  const onSigint = () => void (cancelled = true);
  process.on('SIGINT', onSigint);
  try {
    const input = await loadInput(path, values);
    const { rig, picture } = input;
    const animation = await aboutFile(path, () => pickAnimation(rig, input.animation, motion, values, out));
    const chosen = chooseDeformation(rig, animation, { ...input.puppet, ...(deformation === 'auto' ? {} : { deformation: deformation as 'smooth' | 'rigid' | 'jointed' }) });
    await new Promise((resolve) => setImmediate(resolve));
    if (cancelled) return await stopCancelled(out, onSigint);
    if (chosen.reason && deformation === 'auto') out.stderr(`hone export: note: ${chosen.reason}\n`);
    const texture = cutoutTexture(picture, rig.mask!);
    if (format === 'gltf') {
      const glb = await encodeGlb(chosen.puppet, animation, encodePng(texture), { width: picture.width, height: picture.height });
      await writeFileAtomic(values.output, glb);
      return;
    }
    const layout = await aboutFile(values.size ?? '--size', () => fitLayout(chosen.frames.bounds, parseSize(values.size)));
    const background = parseBackground(values.background, format);
    const frames = await renderAll(chosen.frames.vertices.length, out, () => cancelled, onSigint, (i) =>
      renderFrame(texture, chosen.puppet.mesh.vertices, chosen.frames.vertices[i], chosen.puppet.mesh.triangles, layout, { background }, chosen.frames.references[i]),
    );
    await writeFrames(format, values.output, frames, animation);
  } finally {
    process.off('SIGINT', onSigint);
  }
}

interface LoadedInput {
  readonly rig: Rig;
  readonly picture: Picture;
  readonly animation: Animation | null;
  /** A project's root joint and joint limits (for its keyed IK targets), as puppet options. */
  readonly puppet: { readonly root?: number; readonly limits?: Float64Array };
}

/** A picture, or a project (`.json`, or any file starting with `{`): its picture, rig settings and animation. */
async function loadInput(path: string, values: { detail?: string; 'no-bends'?: boolean }): Promise<LoadedInput> {
  return aboutFile(path, async () => {
    const bytes = await readBytes(path);
    let i = 0;
    while (i < bytes.length && bytes[i] <= 0x20) i++;
    if (path.toLowerCase().endsWith('.json') || bytes[i] === 0x7b) {
      const project = parseProject(new TextDecoder().decode(bytes));
      const picture = projectPicture(project);
      // The project's holes, inner-lines and cuts settings shape its rig (and so its animation's bones). Export poses
      // one piece, the main one, so the Pieces switch is not used here (its attachments cannot be honoured yet).
      const rig = buildRig(picture, projectRigOptions(project, false));
      if (!rig.mask) throw new CliError(path, 'the project\'s picture has no mask');
      return { rig, picture, animation: (project.animation as Animation | null) ?? null, puppet: puppetOptionsOf(project, rig) };
    }
    const picture = await decodePicture(bytes);
    return { rig: buildRig(picture, rigOptionsFrom(values)), picture, animation: null, puppet: {} };
  });
}

/** A project's root and limits when they fit the rebuilt rig (limits: null bound = none). */
function puppetOptionsOf(project: ReturnType<typeof parseProject>, rig: Rig): { root?: number; limits?: Float64Array } {
  const bones = rig.skeleton.bones.length / 2;
  const root = project.rig.root !== null && project.rig.root < rig.skeleton.jointKinds.length ? project.rig.root : undefined;
  const limits = project.limits && project.limits.length === bones ? Float64Array.from(project.limits.flatMap(([lo, hi]) => [lo ?? NaN, hi ?? NaN])) : undefined;
  return { ...(root !== undefined ? { root } : {}), ...(limits ? { limits } : {}) };
}

/** The project's animation, or a preset (default wave), with --fps and --duration applied. */
function pickAnimation(rig: Rig, stored: Animation | null, motion: MotionName | undefined, values: { fps?: string; duration?: string }, out: Output): Animation {
  const fps = values.fps === undefined ? undefined : positive(parseNumber(values.fps, '--fps'), '--fps', 120);
  const duration = values.duration === undefined ? undefined : positive(parseNumber(values.duration, '--duration'), '--duration', 600);
  const boneCount = rig.skeleton.bones.length / 2;
  if (stored && motion === undefined) {
    if (stored.boneCount !== boneCount) throw new CliError('', `the project's animation is for ${stored.boneCount} bones, the rig has ${boneCount}: pass --motion to make a new one`, 'NOT_A_PROJECT');
    return { ...stored, ...(fps ? { fps } : {}), ...(duration ? { duration } : {}) };
  }
  const made = createMotion(motion ?? 'wave', rig.skeleton, buildBoneHierarchy(rig.skeleton), { ...(fps ? { fps } : {}), ...(duration ? { duration } : {}) });
  for (const s of made.substituted) out.stderr(`hone export: note: ${s.role}: ${s.instead}\n`);
  return made.animation;
}

function positive(value: number, flag: string, limit: number): number {
  if (!(value > 0 && value <= limit)) throw new CliError('', `${flag} must lie in (0, ${limit}], got ${value}`);
  return value;
}

function parseSize(text: string | undefined): { width?: number; height?: number } {
  if (text === undefined) return {};
  const match = /^(\d+)x(\d+)$/i.exec(text.trim());
  if (!match) throw new CliError('', `--size needs WxH in pixels (e.g. 512x512), got "${text}"`);
  return { width: Number(match[1]), height: Number(match[2]) };
}

/** `transparent` or `#rrggbb`; default white for GIF (its alpha is 1 bit: smooth edges need a colour), else transparent. */
function parseBackground(text: string | undefined, format: Format): Background {
  const value = text ?? (format === 'gif' ? '#ffffff' : 'transparent');
  if (value === 'transparent') return 'transparent';
  const match = /^#?([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(value);
  if (!match) throw new CliError('', `--background needs #rrggbb or transparent, got "${value}"`);
  return [parseInt(match[1], 16), parseInt(match[2], 16), parseInt(match[3], 16)];
}

/**
 * Renders `count` frames, yielding to the event loop between frames so Ctrl+C is seen (`cancelled`, set by the
 * caller's SIGINT handler `onSigint`). On SIGINT: stops and writes nothing (`stopCancelled`).
 */
async function renderAll(count: number, out: Output, cancelled: () => boolean, onSigint: () => void, render: (i: number) => Picture): Promise<Picture[]> {
  const bar = process.stderr.isTTY ? (done: number) => out.stderr(progressLine(done, count)) : () => {};
  const frames: Picture[] = [];
  try {
    for (let i = 0; i < count && !cancelled(); i++) {
      frames.push(render(i));
      bar(i + 1);
      await new Promise((resolve) => setImmediate(resolve));
    }
  } finally {
    if (process.stderr.isTTY) out.stderr('\r\x1b[K');
  }
  if (cancelled()) return stopCancelled(out, onSigint);
  return frames;
}

/**
 * After Ctrl+C: says nothing was written, removes `onSigint` and re-raises SIGINT with the default handler so the process ends as
 * interrupted (exit status 130 in a shell), the convention for a tool that cleaned up after Ctrl+C.
 */
async function stopCancelled(out: Output, onSigint: () => void): Promise<never> {
  out.stderr('hone export: cancelled, nothing written\n');
  process.off('SIGINT', onSigint);
  process.kill(process.pid, 'SIGINT');
  await new Promise((resolve) => setTimeout(resolve, 2000));
  throw new CliError('', 'cancelled', 'CANCELLED');
}

function progressLine(done: number, total: number): string {
  const width = 30;
  const filled = Math.round((done / total) * width);
  return `\r[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${done}/${total} frames`;
}

/** Encodes and writes; every file goes through a temporary file, and a failure removes what was written. */
async function writeFrames(format: Format, output: string, frames: Picture[], animation: Animation): Promise<void> {
  if (format === 'gif') return writeFileAtomic(output, encodeGif(frames, { fps: animation.fps, loop: animation.loop }));
  if (format === 'apng') return writeFileAtomic(output, encodeApng(frames, animation.fps));
  const stem = join(dirname(output), basename(output, extname(output)));
  const files: [string, Uint8Array | string][] =
    format === 'png-sequence'
      ? encodePngSequence(frames).map((png, i) => [`${stem}-${String(i + 1).padStart(4, '0')}.png`, png])
      : spriteSheetFiles(frames, animation, stem);
  const written: string[] = [];
  try {
    for (const [file, data] of files) {
      await writeFileAtomic(file, data);
      written.push(file);
    }
  } catch (error) {
    await Promise.all(written.map((file) => rm(file, { force: true })));
    throw isHoneError(error) ? error : new CliError(output, `cannot write (${(error as NodeJS.ErrnoException).code ?? (error as Error).message})`);
  }
}

function spriteSheetFiles(frames: Picture[], animation: Animation, stem: string): [string, Uint8Array | string][] {
  const { png, atlas } = encodeSpriteSheet(frames, { name: animation.name, image: `${basename(stem)}.png`, fps: animation.fps });
  return [
    [`${stem}.png`, png],
    [`${stem}.json`, `${JSON.stringify(atlas, null, 2)}\n`],
  ];
}
