import type { Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import { encodePng } from './encodePng.ts';

/** A TexturePacker "hash" atlas frame. */
export interface AtlasFrame {
  readonly frame: { x: number; y: number; w: number; h: number };
  readonly rotated: false;
  readonly trimmed: false;
  readonly spriteSourceSize: { x: number; y: number; w: number; h: number };
  readonly sourceSize: { w: number; h: number };
  /** Seconds from the animation's start (informational). */
  readonly duration?: number;
}

/** A TexturePacker "hash" atlas, as PixiJS's `Spritesheet` reads it. */
export interface SpriteAtlas {
  readonly frames: Record<string, AtlasFrame>;
  /** Frame names per animation, in play order (PixiJS: `sheet.animations[name]`). */
  readonly animations: Record<string, string[]>;
  readonly meta: {
    readonly app: string;
    readonly version: string;
    /** The sheet's file name, relative to the atlas. */
    readonly image: string;
    readonly format: 'RGBA8888';
    readonly size: { w: number; h: number };
    readonly scale: string;
    /** Frames per second of the animation (not part of the TexturePacker format; ignored by readers). */
    readonly fps?: number;
  };
}

/** A packed sprite sheet. */
export interface SpriteSheet {
  /** The sheet as PNG bytes (straight RGBA). */
  readonly png: Uint8Array;
  readonly atlas: SpriteAtlas;
}

/** Options of {@link encodeSpriteSheet}. */
export interface SpriteSheetOptions {
  /** Animation name and frame name prefix, e.g. `wave` → frames `wave-0000`... */
  readonly name: string;
  /** File name the atlas points at (`meta.image`), e.g. `wave.png`. */
  readonly image: string;
  /** Frames per second, recorded in `meta.fps`. */
  readonly fps?: number;
  /** Columns of the grid; default ⌈√frames⌉. */
  readonly columns?: number;
}

/**
 * Packs same-sized frames into a grid sprite sheet (PNG) with a TexturePacker "hash" atlas (untrimmed, unrotated).
 * @param frames Straight RGBA pictures, all the same size.
 * @param options Names, frame rate, grid columns.
 * @returns The sheet's PNG bytes and its atlas (write it as JSON beside the PNG).
 * @throws HoneError `BAD_ARGUMENT` for no frames, frames of different sizes or a sheet over 16384 px.
 * @example const { png, atlas } = encodeSpriteSheet(frames, { name: 'walk', image: 'walk.png' })
 */
export function encodeSpriteSheet(frames: readonly Picture[], options: SpriteSheetOptions): SpriteSheet {
  if (frames.length === 0) throw new HoneError('BAD_ARGUMENT', 'no frames to pack');
  const { width: w, height: h } = frames[0];
  if (frames.some((f) => f.width !== w || f.height !== h)) throw new HoneError('BAD_ARGUMENT', 'frames differ in size');
  const columns = Math.max(1, Math.min(frames.length, options.columns ?? Math.ceil(Math.sqrt(frames.length))));
  const rows = Math.ceil(frames.length / columns);
  const sheetW = columns * w;
  const sheetH = rows * h;
  if (sheetW > 16384 || sheetH > 16384) throw new HoneError('BAD_ARGUMENT', `the sheet would be ${sheetW}×${sheetH} px (limit 16384): use a smaller --size`);
  const data = new Uint8Array(sheetW * sheetH * 4);
  const names: string[] = [];
  const atlasFrames: Record<string, AtlasFrame> = {};
  frames.forEach((frame, i) => {
    const x = (i % columns) * w;
    const y = Math.floor(i / columns) * h;
    for (let row = 0; row < h; row++) data.set(frame.data.subarray(row * w * 4, (row + 1) * w * 4), ((y + row) * sheetW + x) * 4);
    const name = `${options.name}-${String(i).padStart(4, '0')}`;
    names.push(name);
    atlasFrames[name] = {
      frame: { x, y, w, h },
      rotated: false,
      trimmed: false,
      spriteSourceSize: { x: 0, y: 0, w, h },
      sourceSize: { w, h },
      ...(options.fps ? { duration: i / options.fps } : {}),
    };
  });
  return {
    png: encodePng({ width: sheetW, height: sheetH, data }),
    atlas: {
      frames: atlasFrames,
      animations: { [options.name]: names },
      meta: { app: 'hone', version: '0.1.0', image: options.image, format: 'RGBA8888', size: { w: sheetW, h: sheetH }, scale: '1', ...(options.fps ? { fps: options.fps } : {}) },
    },
  };
}
