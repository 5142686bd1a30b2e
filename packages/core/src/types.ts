/**
 * The plain data that flows through Hone's pipeline.
 *
 * Coordinate space everywhere: image pixels, origin at the top-left corner of the picture,
 * x to the right, y down. A pixel (col, row) has its centre at (col, row): contours are traced
 * on pixel centres. Angles are radians unless a name says degrees.
 *
 * Flat typed arrays, delaunator-style: a point list is `[x0, y0, x1, y1, ...]`; index arithmetic
 * replaces pointers; `-1` is the sentinel for "none".
 */

/** An RGBA picture, 8 bits per channel, straight (not premultiplied) alpha, row-major from the top-left. */
export interface Picture {
  /** Width in pixels (> 0). */
  readonly width: number;
  /** Height in pixels (> 0). */
  readonly height: number;
  /** `width * height * 4` bytes: R, G, B, A of pixel (x, y) at `4 * (y * width + x)`. */
  readonly data: Uint8Array | Uint8ClampedArray;
}

/** A binary foreground mask the size of its picture. */
export interface Mask {
  /** Width in pixels. */
  readonly width: number;
  /** Height in pixels. */
  readonly height: number;
  /** `width * height` bytes, row-major: 1 = foreground (the character), 0 = background. */
  readonly data: Uint8Array;
}

/** How a mask was found from a picture. */
export type MaskMethod = 'alpha' | 'background' | 'ink';

/**
 * A closed polygon without a repeated closing point.
 * `points` is `[x0, y0, x1, y1, ...]` in image pixels; the edge from the last point back to the first closes it.
 */
export interface Contour {
  readonly points: Float64Array;
}

/** The contours of one foreground piece: its outer boundary and the boundaries of its holes. */
export interface ContourSet {
  /** The outer boundary: positive `signedArea` (shoelace on y-down coordinates), which is clockwise as seen on screen. */
  readonly outer: Contour;
  /** Inner boundaries (holes), each a closed polygon with negative `signedArea`. Kept as data even where later steps ignore them. */
  readonly holes: readonly Contour[];
}

/** Triangle classes of Teddy's chordal axis, by how many of the triangle's edges lie on the contour. */
export const TriangleClass = {
  /** Two (or three) contour edges: the end of a limb. */
  terminal: 0,
  /** One contour edge: the body of a limb. */
  sleeve: 1,
  /** No contour edge: where parts meet. */
  junction: 2,
} as const;
export type TriangleClass = (typeof TriangleClass)[keyof typeof TriangleClass];

/**
 * A triangle mesh, delaunator-style.
 * - `vertices`: `[x0, y0, ...]`, image pixels; `vertices.length / 2` vertices.
 * - `triangles`: 3 vertex ids per triangle, counter-clockwise on screen in a y-down frame
 *   (robust-predicates' `orient2d(a, b, c)` > 0, i.e. the cross product (b−a)×(c−a) < 0 in y-down pixel coordinates).
 * - `neighbors`: 3 per triangle; `neighbors[3t + k]` is the triangle across the edge from
 *   `triangles[3t + k]` to `triangles[3t + (k + 1) % 3]`, or `-1` when that edge lies on the contour.
 */
export interface TriMesh {
  readonly vertices: Float64Array;
  readonly triangles: Uint32Array;
  readonly neighbors: Int32Array;
}

/** A contour CDT with Teddy's triangle classes: the mesh that pick works on. */
export interface ClassifiedMesh extends TriMesh {
  /** One `TriangleClass` per triangle. */
  readonly classes: Uint8Array;
}

/**
 * Teddy's chordal axis: a graph of points inside the shape.
 * - `vertices`: `[x0, y0, ...]`, image pixels.
 * - `edges`: `[i0, j0, i1, j1, ...]`, pairs of vertex ids.
 * - `vertexTriangles`: per vertex, a triangle of the mesh that holds it (for a vertex at an edge
 *   midpoint, either of the edge's two triangles), or -1.
 * - `vertexWidths`: per vertex, the local width of the shape there in pixels (the length of the chord
 *   whose midpoint it is; for a junction centre, the mean of its three edges' lengths).
 */
export interface ChordalAxis {
  readonly vertices: Float64Array;
  readonly edges: Uint32Array;
  readonly vertexTriangles: Int32Array;
  readonly vertexWidths: Float64Array;
}

/** Kinds of skeleton joint. */
export const JointKind = {
  /** An end point of the axis: the tip of a limb, the head. Degree 1. */
  end: 0,
  /** A branch point (a junction triangle): where parts meet. Degree >= 3. */
  branch: 1,
  /** An extra joint where the axis bends strongly (an elbow, a knee). Degree 2. */
  bend: 2,
} as const;
export type JointKind = (typeof JointKind)[keyof typeof JointKind];

/** Names of joint kinds, indexable by `JointKind`. */
export const jointKindNames = ['end', 'branch', 'bend'] as const;

/**
 * The skeleton: joints joined by straight bones.
 * - `joints`: `[x0, y0, ...]`, image pixels.
 * - `jointKinds`: one `JointKind` per joint.
 * - `jointTriangles`: per joint, the triangle of the classified mesh that holds it (a branch point's
 *   junction triangle; for a joint at an interior edge's midpoint, the triangle on the side away from
 *   the rest of the body where that is defined, else either), or -1.
 * - `bones`: `[a0, b0, a1, b1, ...]`, pairs of joint ids.
 * - `bonePaths`: per bone, the axis vertex ids it follows from its first to its second joint,
 *   concatenated; bone `k` spans `bonePaths[bonePathStarts[k] .. bonePathStarts[k + 1])`.
 */
export interface Skeleton {
  readonly joints: Float64Array;
  readonly jointKinds: Uint8Array;
  readonly jointTriangles: Int32Array;
  readonly bones: Uint32Array;
  readonly bonePaths: Uint32Array;
  readonly bonePathStarts: Uint32Array;
}

/** What a click picked: the paper's step 4. */
export interface PickedPart {
  /** The bone chosen, an index into `skeleton.bones` pairs. */
  readonly bone: number;
  /** The joint the part turns about (the bone's end farther from the click). */
  readonly pivotJoint: number;
  /** The bone's other joint. */
  readonly tipJoint: number;
  /** Ids of the triangles (into the classified mesh) that move. Sorted ascending. */
  readonly triangles: Uint32Array;
  /** True when no bone was a candidate by the two dot products and the nearest bone was taken instead. */
  readonly fallback: boolean;
}

/**
 * One 2D affine transform per bone, 6 numbers each, in the layout of canvas `setTransform(a, b, c, d, e, f)`:
 * a point (x, y) in rest image pixels maps to (a·x + c·y + e, b·x + d·y + f). Bone k's transform is at `6k`.
 */
export type BoneTransforms = Float64Array;

/**
 * A symmetric sparse matrix in compressed sparse column form holding the LOWER triangle only
 * (row index ≥ column index), row indices sorted within each column.
 * - `size`: the matrix is `size × size`.
 * - `columnStarts`: `size + 1` offsets; column j's entries are at `columnStarts[j] .. columnStarts[j + 1])`.
 * - `rowIndices`, `values`: one per stored entry.
 */
export interface SparseSymmetricMatrix {
  readonly size: number;
  readonly columnStarts: Int32Array;
  readonly rowIndices: Int32Array;
  readonly values: Float64Array;
}
