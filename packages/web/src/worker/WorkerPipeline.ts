import type { EditorError, PipelineService } from '../editor/PipelineService.ts';
import type { RigData } from '../model/types.ts';
import type { WorkerRequest, WorkerResponse } from './protocol.ts';

/** Longest side of the copy the pipeline analyses; the rig is mapped back to full resolution. */
export const analysisSide = 1024;

/** The pipeline in a module Web Worker, behind the editor's `PipelineService`. */
export class WorkerPipeline implements PipelineService {
  private readonly worker: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, { resolve: (rig: RigData) => void; reject: (e: EditorError) => void }>();
  /** Analysis copies waiting to be sent with a picture's first request. */
  private readonly fresh = new Map<number, { bitmap: ImageBitmap; width: number; height: number }>();
  /**
   * Per rig of an opaque picture: what lies behind the character (see fillBehind.ts). Keyed by the rig's mesh, which
   * rigs derived from it share (a piece attached, skeleton edits), so they keep the fill.
   */
  private readonly fills = new WeakMap<object, ImageBitmap>();
  /** Milliseconds the worker spent on the last rig. */
  lastMs = 0;
  /** Whether the pipeline honours the character's holes (the Holes setting); applies from the next request. */
  holes = true;
  /** Whether small holes where two parts touch are opened into the outline (core's `openContacts`); from the next request. */
  openContacts = true;
  /** Whether a drawing's inner lines are used as cuts (the Inner lines setting); applies from the next request. */
  innerLines = true;
  /** Whether every piece is rigged, merged into one rig (the Pieces setting); applies from the next request. */
  pieces = false;
  /** With `pieces`: pieces under this fraction of the largest are specks, dropped (the speck setting). */
  minPieceArea = 0.02;

  constructor() {
    this.worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
    this.worker.onmessage = (event: MessageEvent<WorkerResponse>) => {
      const res = event.data;
      const p = this.pending.get(res.id);
      if (!p) return;
      this.pending.delete(res.id);
      if (res.ok) {
        this.lastMs = res.ms;
        if (res.fill) this.fills.set(res.rig.mesh, res.fill);
        p.resolve(res.rig);
      } else p.reject(res.error);
    };
    this.worker.onerror = (event) => {
      event.preventDefault();
      for (const p of this.pending.values()) p.reject({ code: 'WORKER_FAILED', message: `the pipeline worker failed: ${event.message}` });
      this.pending.clear();
    };
  }

  /** Registers a decoded picture: makes its analysis copy (longest side ≤ `analysisSide`). */
  async register(pictureId: number, picture: ImageBitmap): Promise<void> {
    const { width, height } = picture;
    const s = Math.min(1, analysisSide / Math.max(width, height));
    const bitmap = s < 1
      ? await createImageBitmap(picture, { resizeWidth: Math.max(1, Math.round(width * s)), resizeHeight: Math.max(1, Math.round(height * s)), resizeQuality: 'high' })
      : await createImageBitmap(picture);
    this.fresh.set(pictureId, { bitmap, width, height });
  }

  /** What lies behind the character of a rig from an opaque picture, at analysis size; null if none. */
  fillOf(rig: RigData): ImageBitmap | null {
    return this.fills.get(rig.mesh) ?? null;
  }

  rigForPicture(pictureId: number, detail: number, cuts?: readonly Float64Array[]): Promise<RigData> {
    const f = this.fresh.get(pictureId);
    this.fresh.delete(pictureId);
    const req: WorkerRequest = {
      type: 'picture', id: this.nextId++, pictureId, detail, holes: this.holes, openContacts: this.openContacts, bitmap: f?.bitmap, fullWidth: f?.width, fullHeight: f?.height,
      cuts: cuts ?? [], innerLines: this.innerLines, pieces: this.pieces, minPieceArea: this.minPieceArea,
    };
    return this.send(req, f ? [f.bitmap] : []);
  }

  rigForStroke(points: Float64Array, width: number, height: number, detail: number, cuts?: readonly Float64Array[]): Promise<RigData> {
    // Copy: the document keeps its own points for re-runs.
    const copy = points.slice();
    return this.send({ type: 'stroke', id: this.nextId++, points: copy, width, height, detail, holes: this.holes, openContacts: this.openContacts, cuts: cuts ?? [] }, [copy.buffer]);
  }

  private send(req: WorkerRequest, transfer: Transferable[]): Promise<RigData> {
    return new Promise((resolve, reject) => {
      this.pending.set(req.id, { resolve, reject });
      this.worker.postMessage(req, transfer);
    });
  }
}
