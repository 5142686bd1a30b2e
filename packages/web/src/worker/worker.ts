/// <reference lib="webworker" />
// The pipeline runs here so that the page never freezes; messages are plain data (see protocol.ts).
import { buildRig, buildRigFromStroke } from '../../../core/src/pipeline/buildRig.ts';
import type { Picture } from '../../../core/src/types.ts';
import type { WorkerRequest, WorkerResponse } from './protocol.ts';
import { rigBuffers, scaleRig } from './scaleRig.ts';
import { borderColour } from './borderColour.ts';
import { fillBehind } from './fillBehind.ts';
import { toEditorError } from '../editor/PipelineService.ts';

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
  const rig = buildRig(entry.picture, { detail: req.detail });
  // Opaque pictures need the paper behind a part that moves away; alpha pictures are clear already.
  const fill = rig.source === 'alpha' ? null : fillBehind(entry.picture, rig.polygon.points);
  return { rig: scaleRig(rig, entry.fullWidth, entry.fullHeight, entry.background), fill };
}

function rigOfStroke(req: Extract<WorkerRequest, { type: 'stroke' }>) {
  const rig = buildRigFromStroke(req.points, req.width, req.height, { detail: req.detail });
  return scaleRig(rig, req.width, req.height, [255, 255, 255]);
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
