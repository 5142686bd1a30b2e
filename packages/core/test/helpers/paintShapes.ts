// Test-only painter: rasterises capsules, discs and polygons into an RGBA picture (pixel centres inside = painted).
import type { Picture } from '../../src/types.ts';
import { insidePolygon } from '../pick/meshHelpers.ts';

/** A capsule from (x1, y1) to (x2, y2) with radius r, image pixels. */
export type Capsule = readonly [x1: number, y1: number, x2: number, y2: number, r: number];

export interface PaintOptions {
  width: number;
  height: number;
  capsules: readonly Capsule[];
  /** Polygons ([x, y] corners, image pixels) painted too. Default none. */
  polygons?: readonly (readonly (readonly [number, number])[])[];
  /** RGBA of the shape. Default opaque black. */
  ink?: readonly [number, number, number, number];
  /** RGBA of the background. Default opaque white. */
  paper?: readonly [number, number, number, number];
}

/** Paints the union of capsules (a disc is a capsule of zero length) and polygons. */
export function paintShapes({ width, height, capsules, polygons = [], ink = [0, 0, 0, 255], paper = [255, 255, 255, 255] }: PaintOptions): Picture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const colour = capsules.some((c) => insideCapsule(c, x, y)) || polygons.some((p) => insidePolygon(p, x, y)) ? ink : paper;
      data.set(colour, 4 * (y * width + x));
    }
  }
  return { width, height, data };
}

function insideCapsule([x1, y1, x2, y2, r]: Capsule, x: number, y: number): boolean {
  const dx = x2 - x1;
  const dy = y2 - y1;
  const length2 = dx * dx + dy * dy;
  const t = length2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - x1) * dx + (y - y1) * dy) / length2));
  const px = x1 + t * dx - x;
  const py = y1 + t * dy - y;
  return px * px + py * py <= r * r;
}

/**
 * A stick figure in a `size`×`size` picture: head, body, two arms out to the sides, two legs.
 * Returns the picture and where its parts are (image pixels).
 */
export function paintStickFigure(size = 400, options: Partial<PaintOptions> = {}) {
  const s = size / 400;
  const parts = {
    head: [200, 70, 200, 70, 38] as Capsule,
    body: [200, 110, 200, 250, 34] as Capsule,
    leftArm: [200, 140, 60, 190, 14] as Capsule,
    rightArm: [200, 140, 340, 190, 14] as Capsule,
    leftLeg: [190, 240, 130, 370, 16] as Capsule,
    rightLeg: [210, 240, 270, 370, 16] as Capsule,
  };
  const scaled = Object.fromEntries(Object.entries(parts).map(([k, c]) => [k, c.map((v) => v * s) as unknown as Capsule])) as typeof parts;
  const picture = paintShapes({ width: size, height: size, capsules: Object.values(scaled), ...options });
  return {
    picture,
    parts: scaled,
    leftHand: [60 * s, 190 * s] as const,
    rightHand: [340 * s, 190 * s] as const,
    shoulder: [200 * s, 140 * s] as const,
  };
}
