import type { RigData } from '../model/types.ts';
import type { EditorError } from '../editor/PipelineService.ts';

/** Page → worker. Typed arrays and bitmaps are transferred, not copied. */
export type WorkerRequest =
  | {
      readonly type: 'picture';
      readonly id: number;
      readonly pictureId: number;
      /** The picture at analysis size, sent once per picture (later requests reuse the worker's copy). */
      readonly bitmap?: ImageBitmap;
      /** The picture's full size, to map the rig back to full-resolution pixels. */
      readonly fullWidth?: number;
      readonly fullHeight?: number;
      readonly detail: number;
    }
  | {
      readonly type: 'stroke';
      readonly id: number;
      readonly points: Float64Array;
      readonly width: number;
      readonly height: number;
      readonly detail: number;
    };

/** Worker → page. */
export type WorkerResponse =
  | { readonly id: number; readonly ok: true; readonly rig: RigData; readonly fill: ImageBitmap | null; readonly ms: number }
  | { readonly id: number; readonly ok: false; readonly error: EditorError };
