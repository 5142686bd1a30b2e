/// <reference lib="webworker" />
// The pipeline runs here so that the page never freezes; messages are plain data (see protocol.ts).
import { buildRig, buildRigFromStroke } from '../../../core/src/pipeline/buildRig.ts';
import type { Picture } from '../../../core/src/types.ts';
import type { WorkerRequest, WorkerResponse } from './protocol.ts';
import { rigBuffers, scaleRig } from './scaleRig.ts';
import { borderColour } from './borderColour.ts';
import { fillBehind, hiddenPartsOf } from './fillBehind.ts';
import { toEditorError } from '../editor/PipelineService.ts';
import { otherPolygons, piecesRigData } from './piecesRig.ts';

interface CachedPicture {
  readonly picture: Picture;
  readonly fullWidth: number;
  readonly fullHeight: number;
  readonly background: [number, number, number];
}

/** Pictures kept for re-runs at another detail and for undo back to an earlier picture. */
const cache = new Map<number, CachedPicture>();
const cacheSize = 4;

self.onmessage = (event: MessageEvent<WorkerRequest>) => {
  const req = event.data;
  const start = performance.now();
  try {
    const { rig, fill } = req.type === 'picture' ? rigOfPicture(req) : { rig: rigOfStroke(req), fill: null };
    const res: WorkerResponse = { id: req.id, ok: true, rig, fill, ms: performance.now() - start };
    (self as unknown as Worker).postMessage(res, fill ? [...rigBuffers(rig), fill] : rigBuffers(rig));
  } catch (e) {
    const res: WorkerResponse = { id: req.id, ok: false, error: toEditorError(e) };
    (self as unknown as Worker).postMessage(res);
  }
};

function rigOfPicture(req: Extract<WorkerRequest, { type: 'picture' }>) {
  if (req.bitmap) remember(req.pictureId, req.bitmap, req.fullWidth ?? req.bitmap.width, req.fullHeight ?? req.bitmap.height);
  const entry = cache.get(req.pictureId);
  if (!entry) throw { code: 'INTERNAL', message: `picture ${req.pictureId} is not known to the worker` };
  const cuts = (req.cuts ?? []).map((cut) => toAnalysis(cut, entry.picture.width / entry.fullWidth, entry.picture.height / entry.fullHeight));
  const pieces = req.pieces ? { pieces: true, minPieceArea: req.minPieceArea } : {};
  const rig = buildRig(entry.picture, { detail: req.detail, holes: req.holes ?? true, openContacts: req.openContacts ?? true, cuts, innerLines: req.innerLines ?? true, ...pieces });
  // Opaque pictures need the paper behind a part that moves away; alpha pictures are clear already.
  const fill = rig.source === 'alpha' ? null : fillBehind(entry.picture, rig.polygon.points, otherPolygons(rig), hiddenPartsOf(rig));
  return { rig: piecesRigData(rig, (r) => scaleRig(r, entry.fullWidth, entry.fullHeight, entry.background)), fill };
}

function rigOfStroke(req: Extract<WorkerRequest, { type: 'stroke' }>) {
  const rig = buildRigFromStroke(req.points, req.width, req.height, { detail: req.detail, holes: req.holes ?? true, openContacts: req.openContacts ?? true, cuts: req.cuts ?? [] });
  return scaleRig(rig, req.width, req.height, [255, 255, 255]);
}

/** Full-resolution pixels to analysis pixels (the inverse of `scaleRig`'s centre mapping), per axis scale k = analysis / full. */
function toAnalysis(points: Float64Array, kx: number, ky: number): Float64Array {
  const out = new Float64Array(points.length);
  for (let i = 0; i < points.length; i += 2) {
    out[i] = (points[i] + 0.5) * kx - 0.5;
    out[i + 1] = (points[i + 1] + 0.5) * ky - 0.5;
  }
  return out;
}

function remember(pictureId: number, bitmap: ImageBitmap, fullWidth: number, fullHeight: number): void {
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const g = canvas.getContext('2d', { willReadFrequently: true })!;
  g.drawImage(bitmap, 0, 0);
  bitmap.close();
  const data = g.getImageData(0, 0, canvas.width, canvas.height).data;
  const picture: Picture = { width: canvas.width, height: canvas.height, data };
  cache.set(pictureId, { picture, fullWidth, fullHeight, background: borderColour(data, canvas.width, canvas.height) });
  while (cache.size > cacheSize) cache.delete(cache.keys().next().value!);
}
