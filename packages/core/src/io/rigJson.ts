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
  /** Hole polygons honoured by the triangulation, each `[[x, y], ...]` (empty when holes are turned off). */
  holes: [number, number][][];
  /** The contour CDT that pick works on. */
  triangulation: {
    /** `[[x, y], ...]`: the polygon's points, in the same order as `contour`, then each hole's points in order. */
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
  /**
   * The user's cuts of the skeleton's loops (one per hole, from `--loop-cut`): `[[a, b], ...]`, the triangulation
   * vertex ids of each cut chord; the pick's region flood does not cross them. Empty: pick cuts each loop where it
   * is thinnest, away from the picked bone (extension).
   */
  loopCuts?: [number, number][];
  /**
   * The cuts made into the main piece (from `--cuts` and the drawing's inner lines), each the centre line of a slit
   * `[[x, y], ...]`; a notch's first point is its mouth on the contour (extension; absent when there is none).
   */
  cuts?: [number, number][][];
  /**
   * Where holes between touching parts were opened into the contour (extension; absent when none was): each bridge
   * `[ox, oy, hx, hy]`, from the contour's notch to the hole it opened. The contour runs round each bridge.
   */
  contacts?: [number, number, number, number][];
  /** The character's other pieces (with `--pieces`), largest first, each laid out as the top level (extension). */
  pieces?: RigPieceJson[];
  /**
   * Pieces hung on bones of other pieces (extension): `piece` and `target` index pieces with 0 = the top level
   * and k ≥ 1 = `pieces[k - 1]`; `bone` is a bone of the target's skeleton; `anchor` `[x, y]` the point of the bone
   * nearest the attached piece, at rest. Posing moves the attached piece rigidly with the bone.
   */
  attachments?: { piece: number; target: number; bone: number; anchor: [number, number] }[];
}

/** One more piece of the character: the top level's layout, per piece. */
export interface RigPieceJson {
  contour: RigJson['contour'];
  holes: RigJson['holes'];
  triangulation: RigJson['triangulation'];
  axis: RigJson['axis'];
  skeleton: RigJson['skeleton'];
  loopCuts: [number, number][];
}

/** Names of triangle classes, indexable by `TriangleClass`. */
export const triangleClassNames = ['terminal', 'sleeve', 'junction'] as const;
