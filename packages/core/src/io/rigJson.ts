/**
 * The `hone-rig` JSON format, version 1: the contract that `npx hone rig` writes and `npx hone pick`
 * reads. All coordinates in image pixels, origin top-left, y down. Fields may be added in later
 * versions; none is removed or changes meaning.
 */
export interface RigJson {
  format: 'hone-rig';
  version: 1;
  /** Picture (or canvas) width in pixels. */
  width: number;
  /** Picture (or canvas) height in pixels. */
  height: number;
  /** How the foreground was found: `alpha`, `background`, `ink` or `stroke`. */
  source: string;
  /** The outer polygon used for the CDT: `[[x, y], ...]`, not closed (last ≠ first). */
  contour: [number, number][];
  /** Hole polygons, each `[[x, y], ...]`. */
  holes: [number, number][][];
  /** The contour CDT that pick works on. */
  triangulation: {
    /** `[[x, y], ...]`: the polygon's points, in the same order as `contour`. */
    vertices: [number, number][];
    /** `[[a, b, c], ...]` vertex ids, counter-clockwise on screen. */
    triangles: [number, number, number][];
    /** One class per triangle. */
    classes: ('terminal' | 'sleeve' | 'junction')[];
  };
  /** Teddy's chordal axis after pruning. */
  axis: {
    vertices: [number, number][];
    edges: [number, number][];
  };
  /** The skeleton. */
  skeleton: {
    /** `kind`: `end`, `branch` or `bend`; `triangle`: id of the triangle holding the joint, or -1 (extension). */
    joints: { x: number; y: number; kind: 'end' | 'branch' | 'bend'; triangle?: number }[];
    /** `[[i, j], ...]` joint ids. */
    bones: [number, number][];
    /** Per bone, the axis vertex ids it follows from its first joint to its second (extension). */
    paths?: number[][];
  };
}

/** Names of triangle classes, indexable by `TriangleClass`. */
export const triangleClassNames = ['terminal', 'sleeve', 'junction'] as const;
