import { pickPart } from '../../../core/src/pick/pickPart.ts';
import type { PickedPart } from '../../../core/src/types.ts';
import { execute, emptyDoc, redo, resetPoseCommand, setLimitCommand, setRootCommand, togglePinCommand, undo } from '../model/document.ts';
import { foldPose, posePoints, type FoldedPose, type PosedPoints } from '../model/posePoints.ts';
import { deformationOf, type Deformation, type DeformMode } from '../model/deformation.ts';
import { triangleAt } from '../model/barycentric.ts';
import type { Command, Doc, PictureInfo, PoseEdit, RigData, Snapshot } from '../model/types.ts';
import type { ImagePoint, ToolContext, ToolState } from '../tools/ToolState.ts';
import { poseIdle } from '../tools/pose/Idle.ts';
import { penIdle } from '../tools/pen/Idle.ts';
import { ikIdle } from '../tools/ik/Idle.ts';
import { arapIdle } from '../tools/arap/Idle.ts';
import { toEditorError, type EditorError, type PipelineService } from './PipelineService.ts';

/** The tools a user can hold. */
export type ToolName = 'pose' | 'ik' | 'arap' | 'pen';

const idleOf: Record<ToolName, ToolState> = { pose: poseIdle, ik: ikIdle, arap: arapIdle, pen: penIdle };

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
  /** An IK or ARAP edit being dragged, not yet committed. */
  draft: PoseEdit | null = null;
  /** The joint under the pointer in IK mode (a limb end that can be dragged). */
  hoverJoint: number | null = null;
  /** The joint selected for the side panel (root, limits). */
  selectedJoint: number | null = null;
  /** The deformation vertex held in an ARAP drag. */
  arapHandle: number | null = null;
  /** Smooth skinning (default) or the paper's rigid regions. */
  deformMode: DeformMode = 'smooth';
  /** How near (image pixels) the pointer must be to a joint or pin to grab it; the page sets it from its zoom. */
  grabRadius = 12;
  stroke: readonly number[] | null = null;
  lastError: EditorError | null = null;
  /** Pipeline requests in flight. */
  busy = 0;
  /** A message for the status line (what just happened). */
  notice = '';
  private listeners = new Set<() => void>();
  private foldCache: { snapshot: Snapshot; mode: DeformMode; deformation: Deformation; pose: FoldedPose; points: PosedPoints } | null = null;
  private failedRig: RigData | null = null;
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

  // ---- pose ----------------------------------------------------------------------------

  /** The rig's deformation mesh, hierarchy and weights for the document's root; null without a rig or when it cannot be built. */
  deformation(): Deformation | null {
    const s = this.doc.current;
    if (!s.rig || s.rig === this.failedRig) return null;
    try {
      return deformationOf(s.rig, s.rootJoint);
    } catch (e) {
      this.failedRig = s.rig;
      this.lastError = toEditorError(e);
      return null;
    }
  }

  /** The committed pose, folded (cached per snapshot and deformation mode). */
  folded(): FoldedPose | null {
    this.posed();
    return this.foldCache?.snapshot === this.doc.current ? this.foldCache.pose : null;
  }

  /** Joints, CDT vertices and deformation-mesh vertices in the committed pose (cached per snapshot). */
  posed(): PosedPoints | null {
    const s = this.doc.current;
    if (!s.rig) return null;
    const c = this.foldCache;
    if (c && c.snapshot === s && c.mode === this.deformMode) return c.points;
    const d = this.deformation();
    if (!d) return null;
    const weights = this.weights(d);
    const pose = foldPose(s.rig, d, weights, s.pose);
    this.foldCache = { snapshot: s, mode: this.deformMode, deformation: d, pose, points: posePoints(s.rig, d, weights, pose) };
    return this.foldCache.points;
  }

  /** What is shown: the committed pose plus the rotation or IK/ARAP edit being dragged. */
  shown(): PosedPoints | null {
    const base = this.posed();
    const rig = this.doc.current.rig;
    const d = this.deformation();
    if (!base || !rig || !d || (!this.preview && !this.draft)) return base;
    return posePoints(rig, d, this.weights(d), this.withDraft()!);
  }

  /** The committed pose with the edit in progress folded in (the committed pose when nothing is dragged). */
  withDraft(): FoldedPose | null {
    const rig = this.doc.current.rig;
    const d = this.deformation();
    const pose = this.folded();
    if (!rig || !d || !pose) return null;
    const edit = this.preview ? previewEdit(this.preview) : this.draft;
    return edit ? foldPose(rig, d, this.weights(d), [edit], pose) : pose;
  }

  private weights(d: Deformation) {
    return this.deformMode === 'smooth' ? d.smooth : d.rigid;
  }

  setDeformMode(mode: DeformMode): void {
    if (mode === this.deformMode) return;
    this.deformMode = mode;
    this.changed();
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
    this.state = idleOf[tool];
    this.hover = null;
    this.hoverJoint = null;
    this.arapHandle = null;
    this.preview = null;
    this.draft = null;
    this.changed();
  }

  // ---- commands ---------------------------------------------------------------------------

  commit(cmd: Command): void {
    this.doc = execute(this.doc, cmd);
    this.changed();
  }

  undo(): void {
    if (/\.(rotating|drawing|dragging)$/.test(this.state.name)) this.cancel();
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

  /** Hangs the hierarchy from `joint` (undefined: core's default); clears the pose (undoable). */
  setRoot(joint: number | undefined): void {
    const d = this.deformation();
    if (!d) return;
    const cmd = setRootCommand(this.doc.current, joint, d.hierarchy.root);
    if (cmd) this.commit(cmd);
  }

  /** Limits the local angle of the bone that joins `joint` to its parent to [min, max] radians (NaN: no bound). */
  setJointLimit(joint: number, min: number, max: number): void {
    const d = this.deformation();
    const bone = d ? d.hierarchy.jointBone[joint] : -1;
    if (!d || bone < 0) return;
    const cmd = setLimitCommand(this.doc.current, bone, d.hierarchy.boneHead.length, min, max);
    if (cmd) this.commit(cmd);
  }

  /** The limits [min, max] (radians, NaN: none) of the bone joining `joint` to its parent, or null for the root. */
  jointLimit(joint: number): [number, number] | null {
    const d = this.deformation();
    const bone = d ? d.hierarchy.jointBone[joint] : -1;
    if (!d || bone < 0) return null;
    const l = this.doc.current.limits;
    return l ? [l[2 * bone], l[2 * bone + 1]] : [NaN, NaN];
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
      this.selectedJoint = null;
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
    rig: () => this.doc.current.rig,
    deformation: () => this.deformation(),
    pose: () => this.folded(),
    shown: () => this.shown(),
    limits: () => this.doc.current.limits,
    pins: () => this.doc.current.pins ?? new Int32Array(0),
    setDraft: (edit) => {
      this.draft = edit;
    },
    setHoverJoint: (j) => {
      this.hoverJoint = j;
    },
    setHandle: (v) => {
      this.arapHandle = v;
    },
    selectJoint: (j) => {
      this.selectedJoint = j;
    },
    togglePin: (v) => this.commit(togglePinCommand(this.doc.current, v)),
    grabRadius: () => this.grabRadius,
    jointNear: (p, movable) => this.jointNear(p, movable),
    notify: (message) => {
      this.notice = message;
    },
  };

  /** The posed joint nearest to p within the grab radius (only joints with a bone to their parent when `movable`), or null. */
  jointNear(p: ImagePoint, movable = false): number | null {
    const points = this.posed();
    const d = this.deformation();
    if (!points || !d) return null;
    let best: number | null = null;
    let bestDistance = this.grabRadius;
    for (let j = 0; j < points.joints.length >> 1; j++) {
      if (movable && d.hierarchy.jointBone[j] < 0) continue;
      const distance = Math.hypot(points.joints[2 * j] - p.x, points.joints[2 * j + 1] - p.y);
      if (distance <= bestDistance) {
        best = j;
        bestDistance = distance;
      }
    }
    return best;
  }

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
function previewEdit(preview: { part: PickedPart; angle: number }): PoseEdit {
  const { part, angle } = preview;
  return { type: 'rotate', bone: part.bone, pivotJoint: part.pivotJoint, tipJoint: part.tipJoint, region: part.triangles, angle };
}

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
