import type { PickedPart } from '../../../core/src/types.ts';
import type { MotionName } from '../../../core/src/animate/createMotion.ts';
import type { Easing } from '../../../core/src/animate/Animation.ts';
import type { SkeletonEdit } from '../../../core/src/edit/skeletonEditsSchema.ts';
import { execute, emptyDoc, redo, resetPoseCommand, undo } from '../model/document.ts';
import { foldPose, posePoints, type FoldedPose, type PosedPoints } from '../model/posePoints.ts';
import { hasAnyKey, lastTime, type KeySelection } from '../model/keys.ts';
import { deformationOf, type Deformation, type DeformMode } from '../model/deformation.ts';
import { triangleAt } from '../model/barycentric.ts';
import type { Command, Doc, PictureInfo, PoseEdit, RigData, Snapshot } from '../model/types.ts';
import { pipelineSettingsOf, restoredLayers, type PipelineSettings } from '../project/projectExtras.ts';
import type { ImagePoint, ToolState } from '../tools/ToolState.ts';
import { poseIdle } from '../tools/pose/Idle.ts';
import type { SkeletonContext, SkeletonDraft } from '../tools/skeleton/SkeletonContext.ts';
import { moveToLayer } from '../tools/cut/cutActions.ts';
import { toEditorError, type EditorError, type PipelineService } from './PipelineService.ts';
import { applyMotionPreset, deleteSelectedKeys, easeSelectedKeys, keyShownPose, retime } from './animationEdits.ts';
import { animationPoseOf, foldedWithDraft, keyedPointsOf, pointsOfPose, shownPoints, weightsOf } from './poseViews.ts';
import { partDepthFor, type PartDepth } from './partDepth.ts';
import { commitSkeletonEdit, jointLimitOf, limitJoint, setRootJoint } from './jointCommands.ts';
import { jointNearOnPose, pickOnPose } from './pickOnPose.ts';
import { replacedSnapshot } from './replacedSnapshot.ts';
import type { Restore } from './restoredSnapshot.ts';
import { cutJob, detailJob, openWithSettings, pictureJob, strokeJob, type RigJob } from './rigRequests.ts';
import { toolContextOf, type EditorToolContext } from './toolContext.ts';
import { pressAt, switchTool, type ToolName } from './toolInput.ts';

export type { Restore } from './restoredSnapshot.ts';
export { strokeFrame } from './rigRequests.ts';
export type { ToolName } from './toolInput.ts';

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
  /** The joint being dragged in the Skeleton tool, not yet committed. */
  skeletonDraft: SkeletonDraft | null = null;
  /** The joint selected for the side panel (root, limits). */
  selectedJoint: number | null = null;
  /** The deformation vertex held in an ARAP drag. */
  arapHandle: number | null = null;
  /**
   * Jointed (default: each part follows its bone exactly and the seams bend, solved by ARAP), smooth skinning
   * (blended joints that never fold, but a limb hung from a pivot deep in the body lags its bone) or the
   * paper's rigid regions (the seams tear).
   */
  deformMode: DeformMode = 'jointed';
  /** How near (image pixels) the pointer must be to a joint or pin to grab it; the page sets it from its zoom. */
  grabRadius = 12;
  stroke: readonly number[] | null = null;
  lastError: EditorError | null = null;
  /** Pipeline requests in flight. */
  busy = 0;
  /** A message for the status line (what just happened). */
  notice = '';
  /** The timeline's current time, seconds. */
  time = 0;
  /** True while the timeline plays (the page advances `time`). */
  playing = false;
  /** The key selected on the timeline, or null. */
  selectedKey: KeySelection | null = null;
  private listeners = new Set<() => void>();
  private foldCache: { snapshot: Snapshot; mode: DeformMode; time: number; deformation: Deformation; pose: FoldedPose; points: PosedPoints } | null = null;
  private failedRig: RigData | null = null;
  /** Each rig request takes a ticket; only the newest ticket's answer is used (stale results are ignored). */
  private ticket = 0;
  private nextPictureId = 1;
  /** Depth of the rig's contour-CDT triangles (cut parts in front by default), for `depthRig`; see `partLayers`. */
  private layers: PartDepth | null = null;
  /** The part last picked (hovered or turned): what Bring to front / Send back move. */
  lastPicked: PickedPart | null = null;
  /** The piece "Attach to bone" waits to hang: the next click picks the bone (tools/pieces/pieceActions.ts); null: not armed. */
  attachFrom: number | null = null;
  /** Milliseconds, for the tools' double clicks (tests set their own). */
  clock: () => number = () => globalThis.performance.now();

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
    const time = hasAnyKey(s.animation) ? this.time : 0;
    if (c && c.snapshot === s && c.mode === this.deformMode && c.time === time) return c.points;
    const d = this.deformation();
    if (!d) return null;
    const weights = weightsOf(d, this.deformMode);
    const pose = foldPose(s.rig, d, weights, s.pose, this.animationPose(d, time));
    this.foldCache = { snapshot: s, mode: this.deformMode, time, deformation: d, pose, points: posePoints(s.rig, d, weights, pose) };
    return this.foldCache.points;
  }

  /** What the pose edits apply to: the animation's pose at `time` when it has keys, else the rest pose. */
  animationPose(d: Deformation, time = this.time): FoldedPose {
    return animationPoseOf(this, d, time);
  }

  /** Points of the animation's pose at `time` with keyed IK targets and pins re-solved (the onion skin's ghosts). */
  keyedPointsAt(time: number): PosedPoints | null {
    return keyedPointsOf(this, time);
  }

  /** Points of a pose given as angles and a figure affine (the onion skin's keyed poses). */
  pointsOf(pose: { angles: Float64Array; root?: Float64Array }): PosedPoints | null {
    return pointsOfPose(this, pose);
  }

  /** What is shown: the committed pose plus the rotation or IK/ARAP edit being dragged. */
  shown(): PosedPoints | null {
    return shownPoints(this);
  }

  /** The committed pose with the edit in progress folded in (the committed pose when nothing is dragged). */
  withDraft(): FoldedPose | null {
    return foldedWithDraft(this);
  }

  setDeformMode(mode: DeformMode): void {
    if (mode === this.deformMode) return;
    this.deformMode = mode;
    this.changed();
  }

  // ---- timeline ----------------------------------------------------------------------------

  /** Moves the timeline to `time` seconds (clamped to the animation's length). */
  setTime(time: number): void {
    const a = this.doc.current.animation;
    const t = Math.max(0, Math.min(a ? lastTime(a) : 0, time));
    if (t === this.time) return;
    this.time = t;
    this.changed();
  }

  setPlaying(playing: boolean): void {
    if (playing === this.playing) return;
    if (playing && /\.(rotating|drawing|dragging)$/.test(this.state.name)) this.cancel();
    this.playing = playing;
    this.changed();
  }

  selectKey(selection: KeySelection | null): void {
    this.selectedKey = selection;
    this.changed();
  }

  /** Keys the shown pose at the current time (snapped to a frame): the unkeyed pose edits become keys. */
  setKey(): void {
    keyShownPose(this);
  }

  /** Deletes the selected key(s), or those at the current time when none is selected. */
  deleteKey(): void {
    deleteSelectedKeys(this);
  }

  /** Sets the easing of the selected key(s). */
  setKeyEasing(easing: Easing): void {
    easeSelectedKeys(this, easing);
  }

  /** Sets frame rate, duration and looping (undoable); makes an empty animation when there is none yet. */
  setTiming(timing: { fps?: number; duration?: number; loop?: boolean }): void {
    retime(this, timing);
  }

  /** Applies a motion preset to the character (replaces the animation; undoable); returns what it says. */
  applyMotion(name: MotionName): string {
    return applyMotionPreset(this, name);
  }

  // ---- input ------------------------------------------------------------------------------

  pointerDown(p: ImagePoint): void {
    pressAt(this, this.context, p);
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
    this.attachFrom = null;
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
    switchTool(this, this.context, tool);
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
    setRootJoint(this, joint);
  }

  /** Limits the local angle of the bone that joins `joint` to its parent to [min, max] radians (NaN: no bound). */
  setJointLimit(joint: number, min: number, max: number): void {
    limitJoint(this, joint, min, max);
  }

  /** The limits [min, max] (radians, NaN: none) of the bone joining `joint` to its parent, or null for the root. */
  jointLimit(joint: number): [number, number] | null {
    return jointLimitOf(this, joint);
  }

  // ---- pipeline ---------------------------------------------------------------------------

  /**
   * Opens a picture already registered with the pipeline under `picture.id`; `restore` (from a project) gives
   * the detail, root, animation and pose to open it with. A picture opened without one gets contacts opened again
   * (the default, which has no checkbox), whatever an older project opened before had switched off.
   */
  openPicture(picture: PictureInfo, restore?: Restore): Promise<boolean> {
    const detail = restore?.detail ?? this.doc.current.detail;
    const open = () => this.replaceRig(pictureJob(this.pipeline, picture, detail, restore));
    const fresh = 'openContacts' in this.pipeline ? { openContacts: true } : undefined;
    return openWithSettings(this.pipeline, restore?.settings ?? fresh, open, () => Boolean(this.lastError));
  }

  /** The switches the pipeline builds rigs with now (what a project saves). */
  pipelineSettings(): Partial<PipelineSettings> {
    return pipelineSettingsOf(this.pipeline);
  }

  /** Builds a rig from a drawn outline and makes it the document. */
  openStroke(points: Float64Array): Promise<boolean> {
    return this.replaceRig(strokeJob(this.pipeline, this.doc.current, points, this.newPictureId()));
  }

  /** Re-runs the pipeline at another detail (the pose is reset; undo brings the old rig and pose back). */
  setDetail(detail: number): Promise<boolean> {
    const job = detailJob(this.pipeline, this.doc.current, detail);
    return job ? this.replaceRig(job) : Promise.resolve(false);
  }

  /** Adds a cut stroke (`[x0, y0, ...]`, image pixels) and re-runs the pipeline with every cut (undo takes it back). */
  addCut(points: Float64Array): Promise<boolean> {
    const job = cutJob(this.pipeline, this.doc.current, points);
    return job ? this.replaceRig(job) : Promise.resolve(false);
  }

  /** Depth per contour-CDT triangle of the current rig (cut parts in front until moved); null without a rig. */
  partLayers(): Int32Array | null {
    const rig = this.doc.current.rig;
    if (!rig) return null;
    this.layers = partDepthFor(this.layers, rig);
    return this.layers.layers;
  }

  /** Bring to front (+1) or Send back (−1) the part last picked; false when there is none. */
  movePartDepth(direction: 1 | -1): boolean {
    const layers = this.partLayers();
    const part = this.lastPicked;
    if (!layers || !part || part.triangles.length === 0) return false;
    this.layers = { rig: this.doc.current.rig!, layers: moveToLayer(layers, part.triangles, direction) };
    this.notice = direction > 0 ? 'part brought to front' : 'part sent back';
    this.changed();
    return true;
  }

  /** Fails visibly without touching the document (for errors found before the pipeline, e.g. decoding). */
  fail(error: EditorError): void {
    this.lastError = error;
    this.changed();
  }

  /** Asks for `job`'s rig and, when it is still the newest request's answer, makes it the document (one undoable step). */
  private async replaceRig(job: RigJob): Promise<boolean> {
    const ticket = ++this.ticket;
    this.busy++;
    this.changed();
    try {
      const rig = await job.request;
      if (ticket !== this.ticket) return false;
      const before = this.doc.current;
      this.lastError = null;
      this.notice = job.label;
      this.hover = null;
      this.selectedJoint = null;
      this.selectedKey = null;
      this.playing = false;
      const next = replacedSnapshot(before, rig, job, this.layers);
      this.notice = next.notice;
      this.commit({ type: 'replace', label: job.label, before, after: next.snapshot });
      if (next.depth.length > 0) this.layers = { rig: next.rig, layers: restoredLayers(next.rig, next.depth) };
      if (!job.restore) this.time = 0;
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

  /** Appends a skeleton edit as one undoable step; returns why it was skipped, or null when made. */
  skeletonEdit(edit: SkeletonEdit): string | null {
    return commitSkeletonEdit(this, edit);
  }

  /** Runs a Skeleton tool action (remove a joint, set the root) with the tools' view of the editor; redraws. */
  skeletonAction<T>(action: (ctx: SkeletonContext) => T): T {
    this.notice = '';
    const result = action(this.context);
    this.changed();
    return result;
  }

  private readonly context: EditorToolContext = toolContextOf(this);

  /** The posed joint nearest to p within the grab radius (only joints with a bone to their parent when `movable`), or null. */
  jointNear(p: ImagePoint, movable = false): number | null {
    const points = this.posed();
    const d = this.deformation();
    if (!points || !d) return null;
    return jointNearOnPose(points.joints, d.hierarchy, p, this.grabRadius, movable);
  }

  /** The part a click at p would move, picked on the posed skeleton; null outside the character. */
  pickAt(p: ImagePoint): PickedPart | null {
    const rig = this.doc.current.rig;
    const points = this.posed();
    if (!rig || !points || rig.skeleton.bones.length === 0) return null;
    if (triangleAt(rig.mesh, points.vertices, p.x, p.y) < 0) return null;
    const hierarchy = rig.pieces ? this.deformation()?.hierarchy : undefined;
    return (this.lastPicked = pickOnPose(rig, points, hierarchy, p));
  }
}
