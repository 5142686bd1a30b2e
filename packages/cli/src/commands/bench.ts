import { buildRig, type RigTimings } from '@hone/core';
import { parseFlags, parseNumber } from '../args.ts';
import { decodePicture, readBytes } from '../io/readPicture.ts';
import { CliError, aboutFile, type Output } from '../output.ts';
import { rigFlags, rigOptionsFrom } from './rigOptions.ts';

/** Per-input result of `hone bench`: median milliseconds per stage and the sizes of what was built. */
export interface BenchResult {
  file: string;
  width: number;
  height: number;
  runs: number;
  medianMs: { decode: number; mask: number; contour: number; triangulate: number; axis: number; skeleton: number; total: number };
  sizes: { contourPoints: number; triangles: number; axisVertices: number; joints: number; bones: number };
}

/** `hone bench <inputs...> [--runs N]`: runs the pipeline in-process several times per input and prints JSON. */
export async function runBench(args: string[], out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, { runs: { type: 'string' }, ...rigFlags });
  if (positionals.length === 0) throw new CliError('', 'bench needs at least one picture: hone bench <pictures...> [--runs N]');
  const runs = Math.round(parseNumber(values.runs, '--runs', 30));
  if (runs < 1) throw new CliError('', '--runs must be at least 1');
  const options = rigOptionsFrom(values);
  const results: BenchResult[] = [];
  for (const file of positionals) results.push(await aboutFile(file, () => benchOne(file, runs, options)));
  out.stdout(`${JSON.stringify({ node: process.version, runs, results }, null, 2)}\n`);
}

/** Least warm-up before measuring, milliseconds. */
const WARM_UP_MS = 500;
/** Most warm-up runs (a large photo takes a few hundred milliseconds each). */
const MAX_WARM_UP_RUNS = 30;

async function benchOne(file: string, runs: number, options: ReturnType<typeof rigOptionsFrom>): Promise<BenchResult> {
  const bytes = await readBytes(file);
  const decode: number[] = [];
  let picture = await decodePicture(bytes);
  for (let i = 0; i < Math.min(runs, 10); i++) {
    const start = performance.now();
    picture = await decodePicture(bytes);
    decode.push(performance.now() - start);
  }
  const stages: Record<keyof RigTimings | 'total', number[]> = { mask: [], contour: [], triangulate: [], axis: [], skeleton: [], total: [] };
  const timings: RigTimings = { mask: 0, contour: 0, triangulate: 0, axis: 0, skeleton: 0 };
  // Warm-up: lets the JIT compile before measuring, at least 4 runs and half a second (4 runs left the first
  // 1024² silhouette of a process still compiling: its median came out 0.5–1 ms above the same picture's later).
  let rig = buildRig(picture, options);
  const warmUntil = performance.now() + WARM_UP_MS;
  for (let i = 1; i < 4 || (i < MAX_WARM_UP_RUNS && performance.now() < warmUntil); i++) buildRig(picture, options);
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    rig = buildRig(picture, options, timings);
    stages.total.push(performance.now() - start);
    for (const stage of ['mask', 'contour', 'triangulate', 'axis', 'skeleton'] as const) stages[stage].push(timings[stage]);
  }
  return {
    file,
    width: picture.width,
    height: picture.height,
    runs,
    medianMs: {
      decode: median(decode),
      mask: median(stages.mask),
      contour: median(stages.contour),
      triangulate: median(stages.triangulate),
      axis: median(stages.axis),
      skeleton: median(stages.skeleton),
      total: median(stages.total),
    },
    sizes: {
      contourPoints: rig.polygon.points.length / 2,
      triangles: rig.mesh.triangles.length / 3,
      axisVertices: rig.axis.vertices.length / 2,
      joints: rig.skeleton.jointKinds.length,
      bones: rig.skeleton.bones.length / 2,
    },
  };
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  const value = sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
  return Math.round(value * 1000) / 1000;
}
