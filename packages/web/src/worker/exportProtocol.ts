import type { Animation } from '../../../core/src/animate/Animation.ts';
import type { EditorError } from '../editor/PipelineService.ts';

/** The export formats the editor offers. */
export type ExportFormat = 'gif' | 'apng' | 'png-sequence' | 'spritesheet' | 'gltf';

/** Page → export worker: everything an export needs (the worker rebuilds the rig the editor shows). */
export interface ExportRequest {
  readonly format: ExportFormat;
  /** The picture at the size its rig was analysed at (the worker keeps nothing between exports). */
  readonly bitmap: ImageBitmap;
  /**
   * The picture at full size: the texture the frames are drawn from (the rig is built on `bitmap` and scaled up to
   * it, as the editor does). Absent: `bitmap` is the texture too (the animation is then scaled down to it).
   */
  readonly full?: ImageBitmap;
  /** The picture's full size: the animation's pixel values (figure pivot and offsets) are in these pixels. */
  readonly fullWidth: number;
  readonly fullHeight: number;
  /** Joint limits, 2 per bone (radians, NaN: none), for keyed IK targets; absent: none. */
  readonly limits?: Float64Array;
  readonly detail: number;
  /** The hierarchy's root joint (undefined: core's default), as in the editor. */
  readonly root?: number;
  /**
   * The editor's deformation mode, so that the export shows what the preview shows: `rigid`, the paper's rigid
   * parts; `jointed`, the jointed skin (for glTF, whose skin holds weights, as `smooth`, with a note); `smooth` (or
   * absent), smooth skinning unless it folds a triangle or a limb lags (`chooseDeformation`: then rigid parts,
   * and the result's note says why).
   */
  readonly deformation?: 'smooth' | 'rigid' | 'jointed';
  readonly animation: Animation;
  /** Output frame size in pixels; absent: fitted to the character (longest side 512). */
  readonly size?: { readonly width: number; readonly height: number };
  readonly background: 'transparent' | readonly [number, number, number];
  /** File name stem, e.g. `wave`. */
  readonly name: string;
}

/** One file of an export's result. */
export interface ExportFile {
  readonly name: string;
  readonly type: string;
  readonly bytes: Uint8Array;
}

/** Export worker → page. */
export type ExportMessage =
  | { readonly type: 'progress'; readonly done: number; readonly total: number; readonly stage: string }
  | { readonly type: 'done'; readonly files: readonly ExportFile[]; readonly note?: string; readonly ms: number }
  | { readonly type: 'error'; readonly error: EditorError };
