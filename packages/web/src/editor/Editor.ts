import { pickPart } from '../../../core/src/pick/pickPart.ts';
import type { PickedPart } from '../../../core/src/types.ts';
import { execute, emptyDoc, redo, resetPoseCommand, undo } from '../model/document.ts';
import { applyRotation, posePoints, restPoints, type PosedPoints } from '../model/posePoints.ts';
import { triangleAt } from '../model/barycentric.ts';
import type { Command, Doc, PictureInfo, RigData, Snapshot } from '../model/types.ts';
import type { ImagePoint, ToolContext, ToolState } from '../tools/ToolState.ts';
import { poseIdle } from '../tools/pose/Idle.ts';
import { penIdle } from '../tools/pen/Idle.ts';
import { toEditorError, type EditorError, type PipelineService } from './PipelineService.ts';

/** The tools a user can hold. */
export type ToolName = 'pose' | 'pen';

/** Size of the canvas an outline is drawn on when there is no picture yet. */
const defaultCanvas = { width: 1024, height: 768 };

/**
 * The headless editor: the document, the active tool's state machine, and transient feedback
 * (hover, drag preview, stroke in progress). Knows nothing of the DOM; the page feeds it pointer
 * events in image pixels and redraws when it says so.
 */
export class Editor {
  doc: Doc = emptyDoc();
  tool: ToolName = 'pose';
  state: ToolState = poseIdle;
  hover: PickedPart | null = null;
  preview: { part: PickedPart; angle: number } | null = null;
  stroke: readonly number[] | null = null;
  lastError: EditorError | null = null;
  /** Pipeline requests in flight. */
  busy = 0;
  /** A message for the status line (what just happened). */
  notice = '';
  private listeners = new Set<() => void>();
  private posedCache: { snapshot: Snapshot; points: PosedPoints } | null = null;
  /** Each rig request takes a ticket; only the newest ticket's answer is used (stale results are ignored). */
  private ticket = 0;
  private nextPictureId = 1;

  constructor(private readonly pipeline: PipelineService) {}

  get current(): Snapshot {
    return this.doc.current;
  }

  /** Calls `fn` after every change; returns the unsubscribe function. */
  subscribe(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private changed(): void {
    for (const fn of this.listeners) fn();
  }

  /** A fresh id for a picture about to be registered with the pipeline. */
  newPictureId(): number {
    return this.nextPictureId++;
  }

  // ---- pose -------------------------------------------------------------------------------

  /** Mesh vertices and joints in the committed pose (cached per snapshot). */
  posed(): PosedPoints | null {
    const s = this.doc.current;
    if (!s.rig) return null;
    if (this.posedCache?.snapshot !== s) this.posedCache = { snapshot: s, points: posePoints(s.rig, s.pose) };
    return this.posedCache.points;
  }

  /** What is shown: the committed pose plus the rotation being dragged. */
  shown(): PosedPoints | null {
    const base = this.posed();
    const rig = this.doc.current.rig;
    if (!base || !rig || !this.preview) return base;
    return applyRotation(rig, base, { pivotJoint: this.preview.part.pivotJoint, region: this.preview.part.triangles }, this.preview.angle);
  }

  // ---- input ------------------------------------------------------------------------------

  pointerDown(p: ImagePoint): void {
    this.state = this.state.pointerDown?.(this.context, p) ?? this.state;
    this.changed();
  }

  pointerMove(p: ImagePoint): void {
    this.state = this.state.pointerMove?.(this.context, p) ?? this.state;
    this.changed();
  }

  pointerUp(p: ImagePoint): void {
    this.state = this.state.pointerUp?.(this.context, p) ?? this.state;
    this.changed();
  }

  /** Escape, or the pointer left: abandon the gesture in progress. */
  cancel(): void {
    this.state = this.state.cancel?.(this.context) ?? this.state;
    if (this.state.name === 'pose.idle') this.hover = null;
    this.changed();
  }

  /** The pointer left the canvas while not dragging. */
  pointerLeave(): void {
    if (this.state.name === 'pose.hovering') this.cancel();
  }

  setTool(tool: ToolName): void {
    if (this.tool === tool) return;
    this.state.cancel?.(this.context);
    this.tool = tool;
    this.state = tool === 'pose' ? poseIdle : penIdle;
    this.hover = null;
    this.preview = null;
    this.changed();
  }

  // ---- commands ---------------------------------------------------------------------------

  commit(cmd: Command): void {
    this.doc = execute(this.doc, cmd);
    this.changed();
  }

  undo(): void {
    if (this.state.name === 'pose.rotating' || this.state.name === 'pen.drawing') this.cancel();
    this.doc = undo(this.doc);
    this.hover = null;
    this.changed();
  }

  redo(): void {
    this.doc = redo(this.doc);
    this.hover = null;
    this.changed();
  }

  resetPose(): void {
    const cmd = resetPoseCommand(this.doc.current);
    if (cmd) this.commit(cmd);
  }

  // ---- pipeline ---------------------------------------------------------------------------

  /** Opens a picture already registered with the pipeline under `picture.id`. */
  openPicture(picture: PictureInfo): Promise<boolean> {
    const detail = this.doc.current.detail;
    return this.replaceRig(`opened ${picture.name}`, picture, detail, this.pipeline.rigForPicture(picture.id, detail));
  }

  /** Builds a rig from a drawn outline and makes it the document. */
  openStroke(points: Float64Array): Promise<boolean> {
    const s = this.doc.current;
    const frame = strokeFrame(points, s.picture ?? defaultCanvas);
    const picture: PictureInfo = { id: this.newPictureId(), name: 'drawn outline', width: frame.width, height: frame.height, kind: 'stroke', stroke: frame.points };
    return this.replaceRig('drew an outline', picture, s.detail, this.pipeline.rigForStroke(frame.points, frame.width, frame.height, s.detail));
  }

  /** Re-runs the pipeline at another detail (the pose is reset; undo brings the old rig and pose back). */
  setDetail(detail: number): Promise<boolean> {
    const picture = this.doc.current.picture;
    if (!picture) return Promise.resolve(false);
    const request = picture.stroke
      ? this.pipeline.rigForStroke(picture.stroke, picture.width, picture.height, detail)
      : this.pipeline.rigForPicture(picture.id, detail);
    return this.replaceRig(`detail ${Math.round(detail * 100)}%`, picture, detail, request);
  }

  /** Fails visibly without touching the document (for errors found before the pipeline, e.g. decoding). */
  fail(error: EditorError): void {
    this.lastError = error;
    this.changed();
  }

  private async replaceRig(label: string, picture: PictureInfo, detail: number, request: Promise<RigData>): Promise<boolean> {
    const ticket = ++this.ticket;
    this.busy++;
    this.changed();
    try {
      const rig = await request;
      if (ticket !== this.ticket) return false;
      const before = this.doc.current;
      this.lastError = null;
      this.notice = label;
      this.hover = null;
      this.commit({ type: 'replace', label, before, after: { picture, rig, pose: [], detail } });
      return true;
    } catch (e) {
      if (ticket !== this.ticket) return false;
      this.lastError = toEditorError(e);
      return false;
    } finally {
      this.busy--;
      this.changed();
    }
  }

  // ---- the tools' view of the editor ------------------------------------------------------

  private readonly context: ToolContext = {
    pickAt: (p) => this.pickAt(p),
    jointAt: (j) => {
      const joints = this.posed()!.joints;
      return { x: joints[2 * j], y: joints[2 * j + 1] };
    },
    setHover: (part) => {
      this.hover = part;
    },
    setPreview: (preview) => {
      this.preview = preview;
    },
    setStroke: (points) => {
      this.stroke = points;
    },
    commit: (cmd) => this.commit(cmd),
    submitStroke: (points) => {
      void this.openStroke(points);
    },
  };

  /** The part a click at p would move, picked on the posed skeleton; null outside the character. */
  pickAt(p: ImagePoint): PickedPart | null {
    const rig = this.doc.current.rig;
    const points = this.posed();
    if (!rig || !points || rig.skeleton.bones.length === 0) return null;
    if (triangleAt(rig.mesh, points.vertices, p.x, p.y) < 0) return null;
    return pickPart({ ...rig.skeleton, joints: points.joints }, { ...rig.mesh, vertices: points.vertices }, p.x, p.y);
  }
}

/**
 * The canvas a drawn outline lives on: the current frame, grown (and the outline shifted right/down when
 * it reaches past the top or left edge) so that the whole outline and a margin fit inside it.
 */
export function strokeFrame(points: Float64Array, frame: { width: number; height: number }): { points: Float64Array; width: number; height: number } {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < points.length; i += 2) {
    minX = Math.min(minX, points[i]);
    maxX = Math.max(maxX, points[i]);
    minY = Math.min(minY, points[i + 1]);
    maxY = Math.max(maxY, points[i + 1]);
  }
  if (!Number.isFinite(minX)) return { points, ...frame };
  const pad = Math.max(8, 0.05 * Math.max(maxX - minX, maxY - minY));
  const dx = minX < pad ? pad - minX : 0;
  const dy = minY < pad ? pad - minY : 0;
  const shifted = dx || dy ? points.map((v, i) => v + (i % 2 === 0 ? dx : dy)) : points;
  return { points: shifted, width: Math.ceil(Math.max(frame.width + dx, maxX + dx + pad)), height: Math.ceil(Math.max(frame.height + dy, maxY + dy + pad)) };
}
