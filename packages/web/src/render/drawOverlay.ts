import type { PickedPart } from '../../../core/src/types.ts';
import { TriangleClass } from '../../../core/src/types.ts';
import type { RigData } from '../model/types.ts';
import type { PosedPoints } from '../model/posePoints.ts';
import type { View } from './view.ts';

/** The overlay layers a user can toggle. */
export interface Layers {
  contour: boolean;
  triangles: boolean;
  axis: boolean;
  skeleton: boolean;
}

export const defaultLayers: Layers = { contour: true, triangles: false, axis: false, skeleton: true };

/** Colours, shared with the legend in the side panel. */
export const palette = {
  contour: '#0b7a75',
  terminal: 'rgba(228, 87, 46, 0.38)',
  sleeve: 'rgba(76, 159, 112, 0.28)',
  junction: 'rgba(243, 167, 18, 0.55)',
  edge: 'rgba(40, 40, 60, 0.35)',
  axis: '#6a4c93',
  bone: '#1d3557',
  end: '#e63946',
  branch: '#457b9d',
  bend: '#2a9d8f',
  region: 'rgba(255, 196, 0, 0.42)',
  pivot: '#d62828',
  stroke: '#3a2e39',
  root: '#f4a261',
  selected: '#ff006e',
  pin: '#ff006e',
  handle: '#3a86ff',
} as const;

/** Everything the overlay shows at one moment. */
export interface OverlayScene {
  readonly rig: RigData | null;
  readonly points: PosedPoints | null;
  /** Chordal-axis vertices following the posed mesh. */
  readonly axisPoints: Float64Array | null;
  readonly layers: Layers;
  readonly hover: PickedPart | null;
  readonly angle: number | null;
  readonly stroke: readonly number[] | null;
  /** The hierarchy's root joint (marked with a square), or null. */
  readonly root?: number | null;
  /** The joint selected in the side panel (ringed), or null. */
  readonly selectedJoint?: number | null;
  /** The joint an IK press would grab, or null. */
  readonly hoverJoint?: number | null;
  /** Where an IK drag pulls the end joint, or null. */
  readonly ikTarget?: readonly [number, number] | null;
  /** ARAP pins (deformation vertex ids) to show, or null. */
  readonly pins?: Int32Array | null;
  /** The deformation vertex held by an ARAP drag, or null. */
  readonly handle?: number | null;
}

/** Draws the overlay layers on a 2D canvas, in image pixels mapped by `view`. */
export function drawOverlay(g: CanvasRenderingContext2D, view: View, dpr: number, scene: OverlayScene): void {
  g.setTransform(1, 0, 0, 1, 0, 0);
  g.clearRect(0, 0, g.canvas.width, g.canvas.height);
  g.setTransform(dpr * view.scale, 0, 0, dpr * view.scale, dpr * view.ox, dpr * view.oy);
  const px = 1 / view.scale; // one CSS pixel in image pixels
  g.lineJoin = g.lineCap = 'round';
  const { rig, points } = scene;
  if (rig && points) {
    if (scene.hover) drawRegion(g, rig, points.vertices, scene.hover.triangles);
    if (scene.layers.triangles) drawTriangles(g, rig, points.vertices, px);
    if (scene.layers.contour) drawContour(g, rig, points.vertices, px);
    if (scene.layers.axis && scene.axisPoints) drawAxis(g, rig, scene.axisPoints, px);
    if (scene.layers.skeleton) drawSkeleton(g, rig, points.joints, px);
    if (scene.hover) drawPivot(g, points.joints, scene.hover, scene.angle, px);
    drawMarks(g, points, scene, px);
  }
  if (scene.stroke && scene.stroke.length >= 4) drawStroke(g, scene.stroke, px);
}

function trianglePath(g: CanvasRenderingContext2D, tris: Uint32Array, v: Float64Array, t: number): void {
  const a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
  g.moveTo(v[2 * a], v[2 * a + 1]);
  g.lineTo(v[2 * b], v[2 * b + 1]);
  g.lineTo(v[2 * c], v[2 * c + 1]);
  g.closePath();
}

function drawRegion(g: CanvasRenderingContext2D, rig: RigData, v: Float64Array, region: Uint32Array): void {
  g.beginPath();
  for (let i = 0; i < region.length; i++) trianglePath(g, rig.mesh.triangles, v, region[i]);
  g.fillStyle = palette.region;
  g.fill();
}

function drawTriangles(g: CanvasRenderingContext2D, rig: RigData, v: Float64Array, px: number): void {
  const { triangles, classes } = rig.mesh;
  const n = triangles.length / 3;
  for (const [cls, colour] of [[TriangleClass.terminal, palette.terminal], [TriangleClass.sleeve, palette.sleeve], [TriangleClass.junction, palette.junction]] as const) {
    g.beginPath();
    for (let t = 0; t < n; t++) if (classes[t] === cls) trianglePath(g, triangles, v, t);
    g.fillStyle = colour;
    g.fill();
  }
  g.beginPath();
  for (let t = 0; t < n; t++) trianglePath(g, triangles, v, t);
  g.strokeStyle = palette.edge;
  g.lineWidth = px;
  g.stroke();
}

/** Adds the CDT's boundary edges (those with no neighbour), at positions `v` `[x0, y0, ...]`, to the current path. */
function traceBoundary(g: CanvasRenderingContext2D, rig: RigData, v: Float64Array): void {
  const { triangles, neighbors } = rig.mesh;
  for (let e = 0; e < triangles.length; e++) {
    if (neighbors[e] !== -1) continue;
    const a = triangles[e];
    const b = triangles[e - (e % 3) + ((e % 3) + 1) % 3];
    g.moveTo(v[2 * a], v[2 * a + 1]);
    g.lineTo(v[2 * b], v[2 * b + 1]);
  }
}

function drawContour(g: CanvasRenderingContext2D, rig: RigData, v: Float64Array, px: number): void {
  g.beginPath();
  traceBoundary(g, rig, v);
  g.strokeStyle = palette.contour;
  g.lineWidth = 2 * px;
  g.stroke();
}

function drawAxis(g: CanvasRenderingContext2D, rig: RigData, a: Float64Array, px: number): void {
  const edges = rig.axis.edges;
  g.beginPath();
  for (let k = 0; k < edges.length; k += 2) {
    g.moveTo(a[2 * edges[k]], a[2 * edges[k] + 1]);
    g.lineTo(a[2 * edges[k + 1]], a[2 * edges[k + 1] + 1]);
  }
  g.strokeStyle = palette.axis;
  g.lineWidth = 1.5 * px;
  g.stroke();
}

function drawSkeleton(g: CanvasRenderingContext2D, rig: RigData, j: Float64Array, px: number): void {
  const { bones, jointKinds } = rig.skeleton;
  g.beginPath();
  for (let k = 0; k < bones.length; k += 2) {
    g.moveTo(j[2 * bones[k]], j[2 * bones[k] + 1]);
    g.lineTo(j[2 * bones[k + 1]], j[2 * bones[k + 1] + 1]);
  }
  g.strokeStyle = 'rgba(255,255,255,0.85)';
  g.lineWidth = 5 * px;
  g.stroke();
  g.strokeStyle = palette.bone;
  g.lineWidth = 2.5 * px;
  g.stroke();
  const colours = [palette.end, palette.branch, palette.bend];
  for (let i = 0; i < jointKinds.length; i++) {
    g.beginPath();
    g.arc(j[2 * i], j[2 * i + 1], 5 * px, 0, 2 * Math.PI);
    g.fillStyle = colours[jointKinds[i]] ?? palette.bone;
    g.fill();
    g.lineWidth = 1.5 * px;
    g.strokeStyle = '#fff';
    g.stroke();
  }
}

function drawPivot(g: CanvasRenderingContext2D, j: Float64Array, part: PickedPart, angle: number | null, px: number): void {
  const x = j[2 * part.pivotJoint], y = j[2 * part.pivotJoint + 1];
  const tx = j[2 * part.tipJoint], ty = j[2 * part.tipJoint + 1];
  g.beginPath();
  g.moveTo(x, y);
  g.lineTo(tx, ty);
  g.strokeStyle = palette.pivot;
  g.lineWidth = 3 * px;
  g.stroke();
  g.beginPath();
  g.arc(x, y, 9 * px, 0, 2 * Math.PI);
  g.moveTo(x - 14 * px, y);
  g.lineTo(x + 14 * px, y);
  g.moveTo(x, y - 14 * px);
  g.lineTo(x, y + 14 * px);
  g.lineWidth = 2 * px;
  g.stroke();
  if (angle !== null) {
    const label = `${angle >= 0 ? '+' : ''}${((angle * 180) / Math.PI).toFixed(0)}°`;
    g.font = `${13 * px}px system-ui, sans-serif`;
    g.fillStyle = palette.pivot;
    g.fillText(label, x + 14 * px, y - 14 * px);
  }
}

/** Root square, selected and hovered joint rings, the IK target, ARAP pins and handle. */
function drawMarks(g: CanvasRenderingContext2D, points: PosedPoints, scene: OverlayScene, px: number): void {
  const j = points.joints;
  const ring = (x: number, y: number, r: number, colour: string, width: number) => {
    g.beginPath();
    g.arc(x, y, r * px, 0, 2 * Math.PI);
    g.strokeStyle = colour;
    g.lineWidth = width * px;
    g.stroke();
  };
  if (scene.root != null && scene.layers.skeleton) {
    const x = j[2 * scene.root], y = j[2 * scene.root + 1];
    g.strokeStyle = palette.root;
    g.lineWidth = 2.5 * px;
    g.strokeRect(x - 9 * px, y - 9 * px, 18 * px, 18 * px);
  }
  if (scene.selectedJoint != null) ring(j[2 * scene.selectedJoint], j[2 * scene.selectedJoint + 1], 11, palette.selected, 2.5);
  if (scene.hoverJoint != null) ring(j[2 * scene.hoverJoint], j[2 * scene.hoverJoint + 1], 14, palette.handle, 3);
  if (scene.ikTarget) {
    const [x, y] = scene.ikTarget;
    g.beginPath();
    g.moveTo(x - 8 * px, y);
    g.lineTo(x + 8 * px, y);
    g.moveTo(x, y - 8 * px);
    g.lineTo(x, y + 8 * px);
    g.strokeStyle = palette.handle;
    g.lineWidth = 2 * px;
    g.stroke();
  }
  const v = points.deformed;
  if (scene.pins) {
    for (const p of scene.pins) {
      g.beginPath();
      g.arc(v[2 * p], v[2 * p + 1], 6 * px, 0, 2 * Math.PI);
      g.fillStyle = palette.pin;
      g.fill();
      g.lineWidth = 2 * px;
      g.strokeStyle = '#fff';
      g.stroke();
    }
  }
  if (scene.handle != null) ring(v[2 * scene.handle], v[2 * scene.handle + 1], 8, palette.handle, 3);
}

function drawStroke(g: CanvasRenderingContext2D, s: readonly number[], px: number): void {
  g.beginPath();
  g.moveTo(s[0], s[1]);
  for (let i = 2; i < s.length; i += 2) g.lineTo(s[i], s[i + 1]);
  g.strokeStyle = palette.stroke;
  g.lineWidth = 3 * px;
  g.stroke();
  g.setLineDash([6 * px, 6 * px]);
  g.beginPath();
  g.moveTo(s[s.length - 2], s[s.length - 1]);
  g.lineTo(s[0], s[1]);
  g.lineWidth = 1.5 * px;
  g.stroke();
  g.setLineDash([]);
}

/** A faint outline of a pose (the onion skin): the contour of the posed CDT and its bones, in `colour`. */
export function drawGhost(g: CanvasRenderingContext2D, view: View, dpr: number, rig: RigData, points: PosedPoints, colour: string): void {
  g.setTransform(dpr * view.scale, 0, 0, dpr * view.scale, dpr * view.ox, dpr * view.oy);
  const px = 1 / view.scale;
  g.beginPath();
  traceBoundary(g, rig, points.vertices);
  const j = points.joints;
  const bones = rig.skeleton.bones;
  for (let k = 0; k < bones.length; k += 2) {
    g.moveTo(j[2 * bones[k]], j[2 * bones[k] + 1]);
    g.lineTo(j[2 * bones[k + 1]], j[2 * bones[k + 1] + 1]);
  }
  g.setLineDash([5 * px, 4 * px]);
  g.strokeStyle = colour;
  g.lineWidth = 1.8 * px;
  g.stroke();
  g.setLineDash([]);
}
