// ARAP bench: `npx tsx packages/core/bench/arap.bench.ts` prints JSON.
// Star-shaped "characters" of ~5k and ~20k vertices (grid + outline, Delaunay), four pins (the body and three
// arm tips); one arm tip is dragged along a path for 180 frames. Reports medians of the factorisation, the whole
// precomputation (from scratch, and with the mesh's elimination order computed once, `orderArapVertices`, as the
// editor does: factorInMeshOrderMs is what a press then costs) and an ARAP frame (frames 61-180; the first 60, a
// drag's first second at 60 fps, apart), the fill of L with and without the ordering, and, when Python's `libigl` is
// importable, igl.arap_precomputation / igl.arap_solve on the same mesh and pins in the same run.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildArapSystems } from '../src/arap/buildArapSystems.ts';
import { precomputeArap } from '../src/arap/precomputeArap.ts';
import { orderArapVertices } from '../src/arap/orderArapVertices.ts';
import { solveArap } from '../src/arap/solveArap.ts';
import { numericLDLTAlongside } from '../src/solve/numericLDLTAlongside.ts';
import { orderMinimumDegree } from '../src/solve/orderMinimumDegree.ts';
import { symbolicLDLT } from '../src/solve/symbolicLDLT.ts';
import type { TriMesh } from '../src/types.ts';
import { starMesh } from '../test/arap/meshes.ts';
import { nearestVertex as nearestOf } from '../src/math/nearestVertex.ts';

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[sorted.length >> 1];
};
const round = (x: number): number => Math.round(x * 1000) / 1000;

function nearestVertex(mesh: TriMesh, x: number, y: number): number {
  return nearestOf(mesh.vertices, x, y);
}

/** The targets of frame f: every pin at rest except pin 1 (an arm tip), swung along an arc. */
function frameTargets(mesh: TriMesh, pins: Int32Array, frame: number, into: Float64Array): Float64Array {
  for (let k = 0; k < pins.length; k++) (into[2 * k] = mesh.vertices[2 * pins[k]]), (into[2 * k + 1] = mesh.vertices[2 * pins[k] + 1]);
  const angle = 0.6 * Math.sin(frame / 10);
  const x = into[2] - 500;
  const y = into[3] - 500;
  into[2] = 500 + Math.cos(angle) * x - Math.sin(angle) * y;
  into[3] = 500 + Math.sin(angle) * x + Math.cos(angle) * y;
  return into;
}

function benchOurs(mesh: TriMesh, pins: Int32Array, reps: number, frames: number) {
  const n = mesh.vertices.length / 2;
  const pre0 = precomputeArap(mesh, pins);
  const systems = buildArapSystems(mesh.vertices, mesh.triangles, pre0.freeIndex, pre0.pinIndex, pre0.rigidFactor!.size);
  const factorMs: number[] = [];
  const orderMs: number[] = [];
  const precomputeMs: number[] = [];
  const meshOrderMs: number[] = [];
  const orderedFactorMs: number[] = [];
  const orderedPrecomputeMs: number[] = [];
  let ordering: Int32Array = new Int32Array(0);
  for (let r = 0; r < reps; r++) {
    // Once per mesh: its elimination order (the editor keeps it from the first ARAP press on the mesh).
    let t = performance.now();
    ordering = orderArapVertices(mesh.triangles, n);
    meshOrderMs.push(performance.now() - t);
    // A press with it: the free vertices in that order, then the symbolic and numeric factorisations alone.
    t = performance.now();
    const free = new Int32Array(systems.rigid.size);
    let k = 0;
    for (const v of ordering) if (pre0.freeIndex[v] >= 0) free[k++] = pre0.freeIndex[v];
    numericLDLTAlongside(symbolicLDLT(systems.rigid, free), systems.rigid, systems.similarity);
    orderedFactorMs.push(performance.now() - t);
    t = performance.now();
    precomputeArap(mesh, pins, ordering);
    orderedPrecomputeMs.push(performance.now() - t);
  }
  for (let r = 0; r < reps; r++) {
    let t = performance.now();
    const perm = orderMinimumDegree(systems.rigid);
    orderMs.push(performance.now() - t);
    const symbolic = symbolicLDLT(systems.rigid, perm);
    numericLDLTAlongside(symbolic, systems.rigid, systems.similarity); // as precomputeArap does
    factorMs.push(performance.now() - t);
    t = performance.now();
    precomputeArap(mesh, pins);
    precomputeMs.push(performance.now() - t);
  }
  const out = new Float64Array(2 * n);
  const targets = new Float64Array(2 * pins.length);
  const frameMs: number[] = [];
  for (let f = 0; f < frames; f++) {
    frameTargets(mesh, pins, f, targets);
    const t = performance.now();
    solveArap(pre0, targets, out);
    frameMs.push(performance.now() - t);
  }
  const natural = symbolicLDLT(systems.rigid, Int32Array.from({ length: systems.rigid.size }, (_, i) => i));
  return {
    vertices: n,
    triangles: mesh.triangles.length / 3,
    factorMs: round(median(factorMs)),
    orderingMs: round(median(orderMs)),
    precomputeMs: round(median(precomputeMs)),
    meshOrderingMs: round(median(meshOrderMs)),
    factorInMeshOrderMs: round(median(orderedFactorMs)),
    precomputeInMeshOrderMs: round(median(orderedPrecomputeMs)),
    fillLInMeshOrder: precomputeArap(mesh, pins, ordering).rigidFactor!.columnStarts[systems.rigid.size],
    // A drag's first second runs code the engine has not optimised yet: reported apart from the frames after it.
    firstSecondFrameMs: round(median(frameMs.slice(0, warmFrames))),
    frameMs: round(median(frameMs.slice(warmFrames))),
    fillL: pre0.rigidFactor!.columnStarts[pre0.rigidFactor!.size],
    fillLNatural: natural.columnStarts[natural.size],
    fillA: systems.rigid.columnStarts[systems.rigid.size],
    lastFrame: out,
  };
}

const iglScript = String.raw`
import json, sys, time
import numpy as np
import igl
d = json.load(open(sys.argv[1]))
V = np.array(d['V'], dtype=np.float64).reshape(-1, 2)
F = np.array(d['F'], dtype=np.int64).reshape(-1, 3)
b = np.array(d['b'], dtype=np.int32)
frames = [np.array(f, dtype=np.float64).reshape(-1, 2) for f in d['frames']]
out = {}
for iters in d['iters']:
    pre = []
    for r in range(d['reps']):
        data = igl.ARAPData()
        data.max_iter = iters
        t = time.perf_counter(); igl.arap_precomputation(V, F, 2, b, data); pre.append((time.perf_counter() - t) * 1000)
    U = V.copy()
    sol = []
    for bc in frames:
        t = time.perf_counter(); U = igl.arap_solve(bc, data, U); sol.append((time.perf_counter() - t) * 1000)
    out[str(iters)] = {'precomputeMs': float(np.median(pre)), 'frameMs': float(np.median(sol[d['warm']:])), 'last': U.reshape(-1).tolist()}
print(json.dumps(out))
`;

function benchIgl(mesh: TriMesh, pins: Int32Array, reps: number, frames: number) {
  const dir = mkdtempSync(join(tmpdir(), 'hone-arap-'));
  try {
    const targets = new Float64Array(2 * pins.length);
    const frameList = Array.from({ length: frames }, (_, f) => Array.from(frameTargets(mesh, pins, f, targets)));
    writeFileSync(join(dir, 'mesh.json'), JSON.stringify({ V: Array.from(mesh.vertices), F: Array.from(mesh.triangles), b: Array.from(pins), frames: frameList, reps, iters: [1, 10], warm: warmFrames }));
    writeFileSync(join(dir, 'arap.py'), iglScript);
    const text = execFileSync('python3', [join(dir, 'arap.py'), join(dir, 'mesh.json')], { encoding: 'utf8', maxBuffer: 1 << 28 });
    return JSON.parse(text) as Record<string, { precomputeMs: number; frameMs: number; last: number[] }>;
  } catch (error) {
    return { error: String((error as Error).message).split('\n')[0] };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Frames of a drag's first second (60 fps), timed apart: after them the frame time is the median of the next 120. */
const warmFrames = 60;

const report: Record<string, unknown> = {
  method: 'Igarashi, Moscovich & Hughes 2005, two-step closed form (hard pins); step 1 Hermitian LDLᴴ, step 2 real LDLᵀ, AMD ordering',
  targets: { factorMs5k: 15, frameMs5k: 3, frameMs20k: 12 },
};
for (const [label, size] of [['5k', 5000], ['20k', 20000]] as const) {
  const mesh = starMesh(size);
  const pins = Int32Array.from([[500, 500], [960, 500], [500 + 470 * Math.cos(0.4 * Math.PI), 500 + 470 * Math.sin(0.4 * Math.PI)], [500 + 470 * Math.cos(1.2 * Math.PI), 500 + 470 * Math.sin(1.2 * Math.PI)]].map(([x, y]) => nearestVertex(mesh, x, y)));
  const reps = size > 10000 ? 7 : 15;
  const frames = warmFrames + 120;
  const ours = benchOurs(mesh, pins, reps, frames);
  const igl = benchIgl(mesh, pins, Math.min(reps, 5), frames);
  const { lastFrame, ...oursFigures } = ours;
  const entry: Record<string, unknown> = { ours: oursFigures };
  if ('error' in igl) entry.libigl = igl;
  else {
    const libigl: Record<string, unknown> = {};
    for (const [iters, r] of Object.entries(igl)) {
      let gap = 0;
      for (let i = 0; i < r.last.length; i++) gap = Math.max(gap, Math.abs(r.last[i] - lastFrame[i]));
      libigl[`maxIter${iters}`] = {
        precomputeMs: round(r.precomputeMs),
        frameMs: round(r.frameMs),
        precomputeRatio: round(r.precomputeMs / ours.precomputeMs),
        frameRatio: round(r.frameMs / ours.frameMs),
        maxPositionGapPx: round(gap),
      };
    }
    entry.libigl = { note: 'igl.arap_precomputation / igl.arap_solve (Sorkine–Alexa local/global, SPOKES_AND_RIMS energy default), dim 2, warm-started from the previous frame; ratio = libigl ÷ ours', ...libigl };
  }
  report[label] = entry;
}
console.log(JSON.stringify(report, null, 2));
