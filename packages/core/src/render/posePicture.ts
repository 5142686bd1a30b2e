import type { Mask, Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import { dilateMask } from './dilateMask.ts';
import { pushPullFill } from './pushPullFill.ts';
import { renderMesh } from './renderMesh.ts';
import { skirtMesh } from './skirtMesh.ts';
import { fillHiddenBody } from '../cuts/fillHiddenBody.ts';
import { rankMovedTriangles } from './rankMovedTriangles.ts';
import { orderLayerTriangles } from './orderLayerTriangles.ts';

/** Depth order of a posed mesh's parts (cuts: an arm drawn over the body), per triangle of the mesh. */
export interface PoseDepth {
  /** Per triangle, its layer: layers are drawn in ascending order, within a layer still triangles before moved ones. Default all 0. */
  readonly layers?: Int32Array;
  /** Per triangle, 1 when at rest it hides part of the body (a cut part): where it was, the body is filled in from around it. */
  readonly hidesBody?: Uint8Array;
}

/** How far, in pixels, the character's cut-out reaches beyond its mask: takes anti-aliased edge pixels along. */
const CUTOUT_RADIUS = 1;
/** Width of the band drawn outside the mesh's boundary: the cut-out's reach plus the polygon's simplification slack (≤ 1 px). */
const SKIRT_MARGIN = CUTOUT_RADIUS + 1;

/**
 * Draws the picture with its character posed by a deformed mesh: same size, everything else left in place.
 *
 * 1. The character's pixels (the mask dilated by 1 px, so its anti-aliased edge goes along) where the rest
 *    mesh covers them are its texture; everywhere else the texture is transparent.
 * 2. The background is the picture with those pixels filled from the pixels around the character (pyramid
 *    push-pull): a transparent background stays transparent, paper stays paper where a limb moves away.
 * 3. The mesh, with a 2 px skirt along its boundary (the contour CDT runs through the centres of the
 *    boundary pixels and simplification cuts up to a pixel off, so alone it would cut edge pixels), is
 *    texture-mapped: the triangles that did not move into one layer, those that did (a corner more than half a
 *    pixel off its rest place, `rankMovedTriangles`) into another, each layer first-wins (mesh before skirt, so
 *    overlaps never blend twice; the most moved first, so a limb turned across a body a solver nudged goes over it);
 *    the background, then the still layer, then the moved layer, are composited source-over, so a moved
 *    limb goes over the body. A moved part's hinge (the pivot's triangle) stretches.
 *
 * 4. With `depth`: triangles are drawn layer by layer (`layers`, ascending; moved over still within a layer), and
 *    the rest place of the triangles that hide the body (`hidesBody`, a cut part) is filled from the body's own
 *    pixels around it (push-pull restricted to the character, `fillHiddenBody`) rather than from the paper.
 *
 * With `deformed` equal to `rest` the result is the picture itself wherever the picture is opaque or the
 * background transparent. Pixels of the mask the mesh does not reach (specks, corners cut off by the
 * polygon) stay in place.
 *
 * @param picture The picture, straight RGBA.
 * @param mask Its foreground mask (same size).
 * @param rest Rest positions of the mesh `[x0, y0, ...]`, image pixels (origin top-left, y down).
 * @param deformed Deformed positions, same layout.
 * @param triangles 3 vertex ids per triangle.
 * @param depth Optional depth order and hidden body (see above); absent: one layer, the paper's picture.
 * @returns A new picture of the same size.
 * @throws HoneError `BAD_ARGUMENT` when sizes do not match.
 * @example posePicture(picture, mask, mesh.vertices, rotatePart(mesh.vertices, mesh.triangles, part.triangles, px, py, 0.5), mesh.triangles)
 */
export function posePicture(picture: Picture, mask: Mask, rest: Float64Array, deformed: Float64Array, triangles: Uint32Array, depth?: PoseDepth): Picture {
  const { width, height } = picture;
  if (mask.width !== width || mask.height !== height || mask.data.length !== width * height) {
    throw new HoneError('BAD_ARGUMENT', `mask is ${mask.width}×${mask.height}, picture is ${width}×${height}`);
  }
  if (picture.data.length !== width * height * 4) throw new HoneError('BAD_ARGUMENT', 'picture data must hold width × height × 4 bytes');
  if (rest.length !== deformed.length) throw new HoneError('BAD_ARGUMENT', 'rest and deformed vertex arrays differ in length');
  const mesh = skirtMesh(rest, deformed, triangles, SKIRT_MARGIN);
  const cutout = dilateMask(mask.data, width, height, CUTOUT_RADIUS);
  const covered = coverage(mesh.rest, mesh.triangles, width, height);
  const texture = new Uint8ClampedArray(picture.data);
  const background = new Uint8ClampedArray(picture.data);
  const hole = new Uint8Array(width * height);
  const outside = new Uint8Array(width * height);
  for (let i = 0; i < width * height; i++) {
    hole[i] = cutout[i] & covered[i];
    outside[i] = cutout[i] ^ 1;
    if (!hole[i]) texture[4 * i + 3] = 0;
  }
  pushPullFill(background, width, height, outside, hole);
  const textured = { width, height, data: texture };
  // The body's own texture, with the place a cut part hid filled in (the part itself keeps the picture's pixels).
  const hides = depth?.hidesBody;
  const bodyTextured = hides ? { width, height, data: new Uint8ClampedArray(texture) } : textured;
  if (hides) {
    const hidden = coverage(mesh.rest, ownedBy(mesh.triangles, mesh.owners, hides), width, height);
    fillHiddenBody(picture.data, [background, bodyTextured.data], width, height, hole, hidden);
  }
  const displacement = rankMovedTriangles(rest, deformed, triangles);
  const layers = depth?.layers ?? new Int32Array(triangles.length / 3);
  const flags = hides ?? new Uint8Array(triangles.length / 3);
  // Layer by layer, still parts then moved parts (then, within those, the cut parts), each drawn apart where the
  // first triangle to reach a pixel wins (mesh before skirt): overlaps never blend twice, a moved limb goes over the body.
  for (const level of [...new Set(layers)].sort((a, b) => a - b)) {
    for (const layerMoved of [0, 1]) {
      for (const cutPart of hides ? [0, 1] : [0]) {
        const layer = { width, height, data: new Uint8ClampedArray(width * height * 4) };
        const order = orderLayerTriangles(mesh.triangles, mesh.owners, triangles.length / 3, (o) => Number(displacement[o] > 0) === layerMoved && layers[o] === level && flags[o] === cutPart, displacement);
        if (order.length === 0) continue;
        renderMesh(cutPart ? textured : bodyTextured, mesh.rest, mesh.deformed, order, layer, new Uint8Array(width * height));
        compositeOver(background, layer.data);
      }
    }
  }
  return { width, height, data: background };
}

/** 0/1 per pixel: 1 where a pixel centre is covered by the mesh at `positions`. */
function coverage(positions: Float64Array, triangles: Uint32Array, width: number, height: number): Uint8Array {
  // Reuses the renderer with a 1×1 opaque texture: every covered pixel comes out opaque.
  const white = { width: 1, height: 1, data: new Uint8Array([255, 255, 255, 255]) };
  const covered = new Uint8Array(width * height);
  renderMesh(white, positions, positions, triangles, { width, height, data: new Uint8Array(width * height * 4) }, covered);
  return covered;
}

/** The triangles (skirts included) whose owning mesh triangle is flagged. */
function ownedBy(triangles: Uint32Array, owners: Uint32Array, flags: Uint8Array): Uint32Array {
  const out: number[] = [];
  for (let t = 0; t < owners.length; t++) if (flags[owners[t]]) out.push(triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
  return Uint32Array.from(out);
}

/** Straight-alpha source-over of `layer` onto `target` (both RGBA, same size), in place. */
function compositeOver(target: Uint8ClampedArray, layer: Uint8ClampedArray): void {
  for (let o = 0; o < target.length; o += 4) {
    const alpha = layer[o + 3];
    if (alpha === 0) continue;
    if (alpha === 255) {
      target[o] = layer[o]; target[o + 1] = layer[o + 1]; target[o + 2] = layer[o + 2]; target[o + 3] = 255;
      continue;
    }
    const below = (target[o + 3] * (255 - alpha)) / 255;
    const inverse = 1 / (alpha + below);
    target[o] = ((layer[o] * alpha + target[o] * below) * inverse + 0.5) | 0;
    target[o + 1] = ((layer[o + 1] * alpha + target[o + 1] * below) * inverse + 0.5) | 0;
    target[o + 2] = ((layer[o + 2] * alpha + target[o + 2] * below) * inverse + 0.5) | 0;
    target[o + 3] = (alpha + below + 0.5) | 0;
  }
}
