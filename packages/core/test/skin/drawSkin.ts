// Test-only: draws a posed, texture-mapped deformation mesh with its wireframe and skeleton into a PNG (sharp).
import sharp from 'sharp';
import type { Picture } from '../../src/types.ts';
import { renderMesh } from '../../src/render/renderMesh.ts';

export interface SkinDrawing {
  readonly picture: Picture;
  readonly rest: Float64Array;
  readonly posed: Float64Array;
  readonly triangles: Uint32Array;
  /** Posed joints `[x0, y0, ...]` and bones `[a0, b0, ...]`, drawn in red. */
  readonly joints?: Float64Array;
  readonly bones?: Uint32Array;
  /** Optional RGB per vertex, drawn as a dot at each vertex. */
  readonly vertexColours?: Uint8Array;
  /** Optional triangles to outline in magenta (e.g. inverted ones). */
  readonly highlight?: readonly number[];
  /** Extra marks [x, y] drawn as blue crosses (e.g. an IK target). */
  readonly marks?: readonly (readonly [number, number])[];
  readonly wireframe?: boolean;
}

/** Renders onto a white canvas of the picture's size (scaled up `scale` times) and writes a PNG. */
export async function drawSkin(path: string, d: SkinDrawing, scale = 1): Promise<void> {
  const { width, height } = d.picture;
  const target = { width, height, data: new Uint8Array(width * height * 4).fill(255) };
  renderMesh(d.picture, d.rest, d.posed, d.triangles, target);
  const W = width * scale;
  const H = height * scale;
  const rgb = new Uint8Array(W * H * 3);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const s = 4 * (Math.floor(y / scale) * width + Math.floor(x / scale));
      const a = target.data[s + 3] / 255;
      for (let c = 0; c < 3; c++) rgb[3 * (y * W + x) + c] = Math.round(target.data[s + c] * a + 255 * (1 - a));
    }
  }
  const plot = (x: number, y: number, c: readonly number[]) => {
    const xi = Math.round(x * scale);
    const yi = Math.round(y * scale);
    if (xi < 0 || yi < 0 || xi >= W || yi >= H) return;
    rgb.set(c, 3 * (yi * W + xi));
  };
  const line = (x0: number, y0: number, x1: number, y1: number, c: readonly number[], thick = 0) => {
    const n = Math.ceil(Math.hypot(x1 - x0, y1 - y0) * scale) + 1;
    for (let i = 0; i <= n; i++) {
      const x = x0 + ((x1 - x0) * i) / n;
      const y = y0 + ((y1 - y0) * i) / n;
      for (let dx = -thick; dx <= thick; dx++) for (let dy = -thick; dy <= thick; dy++) plot(x + dx / scale, y + dy / scale, c);
    }
  };
  const p = d.posed;
  const t = d.triangles;
  const edge = (a: number, b: number, c: readonly number[], thick = 0) => line(p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1], c, thick);
  if (d.wireframe !== false) {
    for (let k = 0; k < t.length; k += 3) {
      edge(t[k], t[k + 1], [90, 140, 200]);
      edge(t[k + 1], t[k + 2], [90, 140, 200]);
      edge(t[k + 2], t[k], [90, 140, 200]);
    }
  }
  for (const k of d.highlight ?? []) {
    edge(t[3 * k], t[3 * k + 1], [255, 0, 255], 1);
    edge(t[3 * k + 1], t[3 * k + 2], [255, 0, 255], 1);
    edge(t[3 * k + 2], t[3 * k], [255, 0, 255], 1);
  }
  if (d.vertexColours) {
    for (let v = 0; v < p.length / 2; v++) {
      const c = [d.vertexColours[3 * v], d.vertexColours[3 * v + 1], d.vertexColours[3 * v + 2]];
      for (let dx = -1; dx <= 1; dx++) for (let dy = -1; dy <= 1; dy++) plot(p[2 * v] + dx / scale, p[2 * v + 1] + dy / scale, c);
    }
  }
  if (d.joints && d.bones) {
    const j = d.joints;
    for (let k = 0; k < d.bones.length; k += 2) line(j[2 * d.bones[k]], j[2 * d.bones[k] + 1], j[2 * d.bones[k + 1]], j[2 * d.bones[k + 1] + 1], [220, 30, 30], 1);
    for (let k = 0; k < j.length; k += 2) for (let r = -3; r <= 3; r++) { plot(j[k] + r / scale, j[k + 1], [0, 160, 0]); plot(j[k], j[k + 1] + r / scale, [0, 160, 0]); }
  }
  for (const [x, y] of d.marks ?? []) {
    for (let r = -6; r <= 6; r++) {
      plot(x + r / scale, y + r / scale, [0, 0, 255]);
      plot(x + r / scale, y - r / scale, [0, 0, 255]);
    }
  }
  await sharp(rgb, { raw: { width: W, height: H, channels: 3 } }).png().toFile(path);
}

/** A distinct colour per label (hue wheel), grey for -1. */
export function labelColours(labels: ArrayLike<number>): Uint8Array {
  const out = new Uint8Array(3 * labels.length);
  for (let v = 0; v < labels.length; v++) {
    const k = labels[v];
    if (k < 0) {
      out.set([128, 128, 128], 3 * v);
      continue;
    }
    const hue = (k * 137.508) % 360;
    const f = (n: number) => {
      const kk = (n + hue / 60) % 6;
      return Math.round(255 * (1 - Math.max(0, Math.min(kk, 4 - kk, 1))));
    };
    out.set([f(5), f(3), f(1)], 3 * v);
  }
  return out;
}
