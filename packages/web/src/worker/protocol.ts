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
      /** Honour the character's holes (core's `RigOptions.holes`). */
      readonly holes?: boolean;
      /** Open small holes where two parts touch into the outline (core's `RigOptions.openContacts`, default true). */
      readonly openContacts?: boolean;
      /** Cut strokes `[x0, y0, ...]` in full-resolution picture pixels (core's `RigOptions.cuts`). */
      readonly cuts?: readonly Float64Array[];
      /** Use a drawing's inner lines as cuts (core's `RigOptions.innerLines`, default true). */
      readonly innerLines?: boolean;
      /** Rig every piece, specks under `minPieceArea` of the largest dropped (core's `RigOptions.pieces`). */
      readonly pieces?: boolean;
      readonly minPieceArea?: number;
    }
  | {
      readonly type: 'stroke';
      readonly id: number;
      readonly points: Float64Array;
      readonly width: number;
      readonly height: number;
      readonly detail: number;
      readonly holes?: boolean;
      readonly openContacts?: boolean;
      readonly cuts?: readonly Float64Array[];
    };

/** Worker → page. */
export type WorkerResponse =
  | { readonly id: number; readonly ok: true; readonly rig: RigData; readonly fill: ImageBitmap | null; readonly ms: number }
  | { readonly id: number; readonly ok: false; readonly error: EditorError };
