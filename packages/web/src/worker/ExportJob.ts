import type { EditorError } from '../editor/PipelineService.ts';
import type { ExportFile, ExportMessage, ExportRequest } from './exportProtocol.ts';

/** An export running in its own worker. */
export interface ExportJob {
  /** Resolves with the files, or null when cancelled; rejects with an `EditorError`. */
  readonly result: Promise<{ files: readonly ExportFile[]; note?: string; ms: number } | null>;
  /** Stops the export at once (the worker is terminated); `result` resolves with null. */
  cancel(): void;
}

/** Starts an export; `onProgress` hears each step. The request's bitmaps are transferred. */
export function startExport(request: ExportRequest, onProgress: (done: number, total: number, stage: string) => void): ExportJob {
  const worker = new Worker(new URL('./exportWorker.ts', import.meta.url), { type: 'module' });
  let settle: (v: { files: readonly ExportFile[]; note?: string; ms: number } | null) => void = () => {};
  let fail: (e: EditorError) => void = () => {};
  const result = new Promise<{ files: readonly ExportFile[]; note?: string; ms: number } | null>((resolve, reject) => {
    settle = resolve;
    fail = reject;
  });
  worker.onmessage = (event: MessageEvent<ExportMessage>) => {
    const m = event.data;
    if (m.type === 'progress') onProgress(m.done, m.total, m.stage);
    else {
      worker.terminate();
      if (m.type === 'done') settle({ files: m.files, note: m.note, ms: m.ms });
      else fail(m.error);
    }
  };
  worker.onerror = (event) => {
    event.preventDefault();
    worker.terminate();
    fail({ code: 'WORKER_FAILED', message: `the export worker failed: ${event.message}` });
  };
  worker.postMessage(request, request.full ? [request.bitmap, request.full] : [request.bitmap]);
  return {
    result,
    cancel() {
      worker.terminate();
      settle(null);
    },
  };
}
