import type { RigData } from '../model/types.ts';

/** A failure the user should read: a HoneError code (or one of the editor's own) and a sentence. */
export interface EditorError {
  readonly code: string;
  readonly message: string;
}

/** Where rigs come from (the worker in the page; a direct call in tests). Rejects with an `EditorError`. */
export interface PipelineService {
  /** Rig of a picture registered before under `pictureId`, at `detail` in [0, 1], slit along `cuts` (`[x0, y0, ...]`, picture pixels). */
  rigForPicture(pictureId: number, detail: number, cuts?: readonly Float64Array[]): Promise<RigData>;
  /** Rig of a closed outline `[x0, y0, ...]` on a `width` × `height` canvas, slit along `cuts`. */
  rigForStroke(points: Float64Array, width: number, height: number, detail: number, cuts?: readonly Float64Array[]): Promise<RigData>;
}

/** Turns anything thrown into an `EditorError`. */
export function toEditorError(e: unknown): EditorError {
  if (e && typeof e === 'object' && 'code' in e && 'message' in e) {
    return { code: String((e as EditorError).code), message: String((e as EditorError).message) };
  }
  return { code: 'INTERNAL', message: e instanceof Error ? e.message : String(e) };
}
