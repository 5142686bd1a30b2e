import type { Rig } from '../../../core/src/pipeline/buildRig.ts';
import type { Mask } from '../../../core/src/types.ts';
import type { RigData } from '../model/types.ts';

/**
 * The parts of a rig the editor needs, mapped from analysis pixels to full-resolution pixels:
 * a pixel centre c at analysis scale lands on (c + 0.5) * s - 0.5 at full scale, per axis.
 */
export function scaleRig(rig: Rig, fullWidth: number, fullHeight: number, background: [number, number, number]): RigData {
  const sx = fullWidth / rig.width;
  const sy = fullHeight / rig.height;
  const map = (points: Float64Array): Float64Array => {
    if (sx === 1 && sy === 1) return points;
    const out = new Float64Array(points.length);
    for (let i = 0; i < points.length; i += 2) {
      out[i] = (points[i] + 0.5) * sx - 0.5;
      out[i + 1] = (points[i + 1] + 0.5) * sy - 0.5;
    }
    return out;
  };
  const widths = rig.axis.vertexWidths.map((w) => w * Math.sqrt(sx * sy));
  return {
    width: fullWidth,
    height: fullHeight,
    source: rig.source,
    polygon: { points: map(rig.polygon.points) },
    mesh: { ...rig.mesh, vertices: map(rig.mesh.vertices) },
    axis: { ...rig.axis, vertices: map(rig.axis.vertices), vertexWidths: widths },
    skeleton: { ...rig.skeleton, joints: map(rig.skeleton.joints) },
    cuts: (rig.cuts ?? []).map(map),
    background,
    analysisScale: rig.width / fullWidth,
  };
}

/** Every buffer of a rig, for `postMessage`'s transfer list (each listed once). */
export function rigBuffers(rig: RigData): ArrayBuffer[] {
  const arrays = [
    rig.polygon.points, rig.mesh.vertices, rig.mesh.triangles, rig.mesh.neighbors, rig.mesh.classes,
    rig.axis.vertices, rig.axis.edges, rig.axis.vertexTriangles, rig.axis.vertexWidths,
    rig.skeleton.joints, rig.skeleton.jointKinds, rig.skeleton.jointTriangles, rig.skeleton.bones,
    rig.skeleton.bonePaths, rig.skeleton.bonePathStarts,
  ];
  return [...new Set(arrays.map((a) => a.buffer as ArrayBuffer))];
}

/**
 * A mask at analysis size resampled to full size: bilinear on the 0/1 values at the pixel's analysis position
 * (the same centre mapping as `scaleRig`), kept where ≥ 0.5, so the edge is smooth rather than blocky.
 */
export function scaleMask(mask: Mask, fullWidth: number, fullHeight: number): Mask {
  if (mask.width === fullWidth && mask.height === fullHeight) return mask;
  const out = new Uint8Array(fullWidth * fullHeight);
  const kx = mask.width / fullWidth, ky = mask.height / fullHeight;
  const { data, width, height } = mask;
  for (let y = 0; y < fullHeight; y++) {
    const v = Math.min(height - 1, Math.max(0, (y + 0.5) * ky - 0.5));
    const y0 = Math.floor(v), y1 = Math.min(height - 1, y0 + 1), fy = v - y0;
    for (let x = 0; x < fullWidth; x++) {
      const u = Math.min(width - 1, Math.max(0, (x + 0.5) * kx - 0.5));
      const x0 = Math.floor(u), x1 = Math.min(width - 1, x0 + 1), fx = u - x0;
      const top = data[y0 * width + x0] * (1 - fx) + data[y0 * width + x1] * fx;
      const bottom = data[y1 * width + x0] * (1 - fx) + data[y1 * width + x1] * fx;
      out[y * fullWidth + x] = top * (1 - fy) + bottom * fy >= 0.5 ? 1 : 0;
    }
  }
  return { width: fullWidth, height: fullHeight, data: out };
}
