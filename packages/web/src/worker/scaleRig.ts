import type { Rig } from '../../../core/src/pipeline/buildRig.ts';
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
