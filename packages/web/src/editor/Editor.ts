import { pickPart } from '../../../core/src/pick/pickPart.ts';
import type { PickedPart } from '../../../core/src/types.ts';
import { execute, emptyDoc, redo, resetPoseCommand, setLimitCommand, setRootCommand, togglePinCommand, undo } from '../model/document.ts';
import { foldPose, posePoints, restPose, type FoldedPose, type PosedPoints } from '../model/posePoints.ts';
import { sampleAnimation } from '../../../core/src/animate/sampleAnimation.ts';
import { createMotion, type MotionName } from '../../../core/src/animate/createMotion.ts';
import type { Animation, Easing } from '../../../core/src/animate/Animation.ts';
import { deleteKeys, emptyAnimation, lastTime, hasAnyKey, hasKey, setEasing, setKeys, snapTime, type KeySelection } from '../model/keys.ts';
import { deformationOf, type Deformation, type DeformMode } from '../model/deformation.ts';
import { keyedPoints, keyedPose, keyTargets } from '../model/animatedPose.ts';
import { triangleAt } from '../model/barycentric.ts';
import type { Command, Doc, PictureInfo, PoseEdit, RigData, Snapshot } from '../model/types.ts';
import type { ImagePoint, ToolContext, ToolState } from '../tools/ToolState.ts';
import { poseIdle } from '../tools/pose/Idle.ts';
import { penIdle } from '../tools/pen/Idle.ts';
import { ikIdle } from '../tools/ik/Idle.ts';
import { arapIdle } from '../tools/arap/Idle.ts';
import { toEditorError, type EditorError, type PipelineService } from './PipelineService.ts';
import { skeletonIdle } from '../tools/skeleton/Idle.ts';
import type { SkeletonContext, SkeletonDraft } from '../tools/skeleton/SkeletonContext.ts';
import { skeletonEditCommand } from '../tools/skeleton/skeletonEditCommand.ts';
import { editRootOf, skeletonEditsOf, skippedEditsOf, withSkeletonEdits } from '../tools/skeleton/editedRig.ts';
import type { SkeletonEdit } from '../../../core/src/edit/skeletonEditsSchema.ts';
import { cutIdle } from '../tools/cut/Idle.ts';
import type { CutContext } from '../tools/cut/CutContext.ts';
import { cutArrays, defaultLayers, moveToLayer, withCut } from '../tools/cut/cutActions.ts';
import { pickCutPart } from '../../../core/src/cuts/pickCutPart.ts';
import { pickPieceAt } from '../model/pieces.ts';
import { attachAt } from '../tools/pieces/pieceActions.ts';
import { applyPipelineSettings, attachmentsOf, changedLayers, pipelineSettingsOf, restoredLayers, withAttachments, type PipelineSettings, type SavedAttachment, type SavedLayer } from '../project/projectExtras.ts';

/** The tools a user can hold. */
export type ToolName = 'pose' | 'ik' | 'arap' | 'pen' | 'skeleton' | 'cut';

const idleOf: Record<ToolName, ToolState> = { pose: poseIdle, ik: ikIdle, arap: arapIdle, pen: penIdle, skeleton: skeletonIdle, cut: cutIdle };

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
  /** The joint being dragged in the Skeleton tool, not yet committed. */
  skeletonDraft: SkeletonDraft | null = null;
  /** The joint selected for the side panel (root, limits). */
  selectedJoint: number | null = null;
  /** The deformation vertex held in an ARAP drag. */
  arapHandle: number | null = null;
  /**
   * The paper's rigid regions (default: each part follows its bone exactly) or smooth skinning (blended
   * joints; core's weights still let long limbs lag behind their bones, so it is opt-in for now).
   */
  deformMode: DeformMode = 'rigid';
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
  private layers: { rig: RigData; layers: Int32Array } | null = null;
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
    const weights = this.weights(d);
    const pose = foldPose(s.rig, d, weights, s.pose, this.animationPose(d, time));
    this.foldCache = { snapshot: s, mode: this.deformMode, time, deformation: d, pose, points: posePoints(s.rig, d, weights, pose) };
    return this.foldCache.points;
  }

  /** What the pose edits apply to: the animation's pose at `time` when it has keys, else the rest pose. */
  animationPose(d: Deformation, time = this.time): FoldedPose {
    const a = this.doc.current.animation;
    if (!hasAnyKey(a) || a.boneCount !== d.hierarchy.boneHead.length) return restPose(d);
    // Keyed IK targets and ARAP pins are re-solved at every time (core's solveKeyedIK / sculptKeyedPins).
    return keyedPose(this.doc.current.rig!, d, this.weights(d), a, time, this.doc.current.limits);
  }

  /** Points of the animation's pose at `time` with keyed IK targets and pins re-solved (the onion skin's ghosts). */
  keyedPointsAt(time: number): PosedPoints | null {
    const rig = this.doc.current.rig;
    const d = this.deformation();
    if (!rig || !d) return null;
    return posePoints(rig, d, this.weights(d), this.animationPose(d, time));
  }

  /** Points of a pose given as angles and a figure affine (the onion skin's keyed poses). */
  pointsOf(pose: { angles: Float64Array; root?: Float64Array }): PosedPoints | null {
    const rig = this.doc.current.rig;
    const d = this.deformation();
    if (!rig || !d || pose.angles.length !== d.hierarchy.boneHead.length) return null;
    return posePoints(rig, d, this.weights(d), { angles: pose.angles, root: pose.root, rest: d.mesh.vertices });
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

  /** Commits a new animation (and pose edits) as one undoable step. */
  private changeAnimation(label: string, after: Animation | undefined, poseAfter: readonly PoseEdit[] = this.doc.current.pose): void {
    const s = this.doc.current;
    this.commit({ type: 'animation', label, before: s.animation, after, poseBefore: s.pose, poseAfter });
  }

  /** Keys the shown pose at the current time (snapped to a frame): the unkeyed pose edits become keys. */
  setKey(): void {
    const s = this.doc.current;
    const d = this.deformation();
    const pose = this.folded();
    if (!s.rig || !d || !pose) return;
    const boneCount = d.hierarchy.boneHead.length;
    let a = s.animation && s.animation.boneCount === boneCount ? s.animation : undefined;
    if (!a) a = emptyAnimation(boneCount, figurePivotOf(s.rig));
    const time = snapTime(a, this.time);
    this.time = time;
    this.selectedKey = { time, bone: null };
    this.notice = `key set at ${time.toFixed(2)} s`;
    const shown = this.posed();
    const before = a;
    const keyed = setKeys(a, time, pose.angles, pose.root);
    const rig = s.rig, weights = this.weights(d);
    const withTargets = shown
      ? keyTargets(keyed, before, time, { rig, d, edits: s.pose, pins: s.pins, shown, poseAt: (t) => keyedPoints(rig, d, weights, before, t, s.limits) })
      : keyed;
    this.changeAnimation('set key', withTargets, []);
  }

  /** Deletes the selected key(s), or those at the current time when none is selected. */
  deleteKey(): void {
    const a = this.doc.current.animation;
    const sel = this.selectedKey ?? (a ? { time: snapTime(a, this.time), bone: null } : null);
    if (!a || !sel || !hasKey(a, sel)) return;
    this.selectedKey = null;
    this.notice = `key deleted at ${sel.time.toFixed(2)} s`;
    this.changeAnimation('delete key', deleteKeys(a, sel));
  }

  /** Sets the easing of the selected key(s). */
  setKeyEasing(easing: Easing): void {
    const a = this.doc.current.animation;
    const sel = this.selectedKey;
    if (!a || !sel || !hasKey(a, sel)) return;
    this.changeAnimation('easing', setEasing(a, sel, easing));
  }

  /** Sets frame rate, duration and looping (undoable); makes an empty animation when there is none yet. */
  setTiming(timing: { fps?: number; duration?: number; loop?: boolean }): void {
    const s = this.doc.current;
    const d = this.deformation();
    if (!s.rig || !d) return;
    const a = s.animation ?? emptyAnimation(d.hierarchy.boneHead.length, figurePivotOf(s.rig));
    const fps = timing.fps !== undefined && timing.fps > 0 && timing.fps <= 120 ? timing.fps : a.fps;
    const duration = timing.duration !== undefined && timing.duration > 0 && timing.duration <= 600 ? timing.duration : a.duration;
    const loop = timing.loop ?? a.loop;
    if (s.animation && fps === a.fps && duration === a.duration && loop === a.loop) return;
    this.time = Math.min(this.time, lastTime({ fps, duration, loop }));
    this.changeAnimation('timing', { ...a, fps, duration, loop });
  }

  /** Applies a motion preset to the character (replaces the animation; undoable); returns what it says. */
  applyMotion(name: MotionName): string {
    const s = this.doc.current;
    const d = this.deformation();
    if (!s.rig || !d) return '';
    const fps = s.animation?.fps ?? 24;
    const motion = createMotion(name, s.rig.skeleton, d.hierarchy, { fps });
    const notes = motion.substituted.map((x) => `${x.role}: ${x.instead}`);
    this.notice = `${name} applied${notes.length ? ` — ${notes.join('; ')}` : ''}`;
    this.time = 0;
    this.selectedKey = null;
    this.changeAnimation(`${name} preset`, motion.animation, []);
    return this.notice;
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
    this.notice = '';
    if (this.playing) this.setPlaying(false);
    if (this.attachFrom !== null) {
      attachAt(this, p);
      this.changed();
      return;
    }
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
    this.state.cancel?.(this.context);
    this.tool = tool;
    this.state = idleOf[tool];
    this.hover = null;
    this.hoverJoint = null;
    this.arapHandle = null;
    this.skeletonDraft = null;
    this.preview = null;
    this.draft = null;
    // The skeleton is edited at rest: a pose on screen would put the joints elsewhere than they are grabbed.
    if (tool === 'skeleton' && this.doc.current.pose.length > 0) {
      this.resetPose();
      this.notice = 'pose reset: the skeleton is edited at rest (undo brings the pose back)';
    }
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

  /**
   * Opens a picture already registered with the pipeline under `picture.id`; `restore` (from a project) gives
   * the detail, root, animation and pose to open it with.
   */
  openPicture(picture: PictureInfo, restore?: Restore): Promise<boolean> {
    const detail = restore?.detail ?? this.doc.current.detail;
    const cuts = cutArrays(restore?.cuts);
    // A project's switches (Holes, Inner lines, Pieces, specks) go to the pipeline first; put back if it does not open.
    const settingsBefore = restore?.settings ? applyPipelineSettings(this.pipeline, restore.settings) : null;
    const opened = this.replaceRig(`opened ${picture.name}`, picture, detail, this.pipeline.rigForPicture(picture.id, detail, cuts), restore);
    if (!settingsBefore) return opened;
    return opened.then((ok) => {
      if (!ok && this.lastError) applyPipelineSettings(this.pipeline, settingsBefore);
      return ok;
    });
  }

  /** The switches the pipeline builds rigs with now (what a project saves). */
  pipelineSettings(): Partial<PipelineSettings> {
    return pipelineSettingsOf(this.pipeline);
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
    const cuts = this.doc.current.cuts;
    const request = picture.stroke
      ? this.pipeline.rigForStroke(picture.stroke, picture.width, picture.height, detail, cutArrays(cuts))
      : this.pipeline.rigForPicture(picture.id, detail, cutArrays(cuts));
    return this.replaceRig(`detail ${Math.round(detail * 100)}%`, picture, detail, request, cuts?.length ? { detail, cuts } : undefined, true);
  }

  /** Adds a cut stroke (`[x0, y0, ...]`, image pixels) and re-runs the pipeline with every cut (undo takes it back). */
  addCut(points: Float64Array): Promise<boolean> {
    const s = this.doc.current;
    const picture = s.picture;
    if (!picture) return Promise.resolve(false);
    const cuts = withCut(s.cuts, points);
    const request = picture.stroke
      ? this.pipeline.rigForStroke(picture.stroke, picture.width, picture.height, s.detail, cutArrays(cuts))
      : this.pipeline.rigForPicture(picture.id, s.detail, cutArrays(cuts));
    return this.replaceRig(`cut ${cuts.length}`, picture, s.detail, request, { detail: s.detail, cuts }, true);
  }

  /** Depth per contour-CDT triangle of the current rig (cut parts in front until moved); null without a rig. */
  partLayers(): Int32Array | null {
    const rig = this.doc.current.rig;
    if (!rig) return null;
    // Per contour-CDT triangle: rigs that share the mesh (skeleton edits, an attached piece) keep the depth order.
    if (this.layers?.rig.mesh !== rig.mesh) this.layers = { rig, layers: defaultLayers(rig) };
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

  private async replaceRig(label: string, picture: PictureInfo, detail: number, request: Promise<RigData>, restore?: Restore, keepEdits = false): Promise<boolean> {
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
      this.selectedKey = null;
      this.playing = false;
      // The skeleton edits replay on the new rig (another detail keeps them where they still make sense).
      const edits = restore?.skeletonEdits ?? (keepEdits ? skeletonEditsOf(before.rig) : []);
      // So do the pieces' attachments and the changed depths of cut parts (a project's, or the rig's before a re-run).
      const attachments = restore?.attachments ?? (keepEdits ? attachmentsOf(before.rig) : []);
      const depth = restore?.partLayers ?? (keepEdits && before.rig && this.layers?.rig.mesh === before.rig.mesh ? changedLayers(before.rig, this.layers.layers) : []);
      const linked = withAttachments(withSkeletonEdits(rig, edits), attachments);
      const edited = linked.rig;
      const after = restoredSnapshot(picture, edited, detail, restore, (note) => (this.notice = note));
      const skipped = skippedEditsOf(edited).length;
      if (edits.length > 0) this.notice = `${this.notice} — ${edits.length - skipped} of ${edits.length} skeleton edit(s) applied${skipped ? `, ${skipped} skipped (${edited.pieces ? 'not on several pieces: turn Pieces off' : 'no such joint at this detail'})` : ''}`;
      if (linked.skipped > 0) this.notice = `${this.notice} — ${linked.skipped} attachment(s) left out (no such piece)`;
      this.commit({ type: 'replace', label, before, after: { ...after, rootJoint: editRootOf(edited) ?? after.rootJoint } });
      if (depth.length > 0) this.layers = { rig: edited, layers: restoredLayers(edited, depth) };
      if (!restore) this.time = 0;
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
    const outcome = skeletonEditCommand(this.doc.current, edit);
    if ('skipped' in outcome) return outcome.skipped;
    this.commit(outcome.command);
    return null;
  }

  /** Runs a Skeleton tool action (remove a joint, set the root) with the tools' view of the editor; redraws. */
  skeletonAction<T>(action: (ctx: SkeletonContext) => T): T {
    this.notice = '';
    const result = action(this.context);
    this.changed();
    return result;
  }

  private readonly context: SkeletonContext & CutContext = {
    skeletonEdit: (edit) => this.skeletonEdit(edit),
    setSkeletonDraft: (draft) => {
      this.skeletonDraft = draft;
    },
    now: () => this.clock(),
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
    submitCut: (points: Float64Array) => {
      void this.addCut(points);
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
    if (rig.pieces) {
      // Several pieces: the paper's pick on the piece under the pointer, at its posed place.
      const d = this.deformation();
      return (this.lastPicked = pickPieceAt({ ...rig, pieces: rig.pieces }, points.vertices, points.joints, d?.hierarchy, p.x, p.y));
    }
    // With cuts, at rest, the bone is found by its axis path as seen from the click (a cut part lies over the body).
    const atRest = rig.cuts?.length && points.joints.every((v, i) => Math.abs(v - rig.skeleton.joints[i]) < 1e-6);
    const part = atRest
      ? pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts!, p.x, p.y)
      : pickPart({ ...rig.skeleton, joints: points.joints }, { ...rig.mesh, vertices: points.vertices }, p.x, p.y);
    this.lastPicked = part;
    return part;
  }
}

/** What a project brings back besides its picture. */
export interface Restore {
  readonly detail: number;
  /** The project's skeleton edits, replayed on the rebuilt rig. */
  readonly skeletonEdits?: readonly SkeletonEdit[];
  readonly rootJoint?: number;
  readonly animation?: Animation;
  /** The still pose (local angle per bone and the figure's affine), or with `relative` unkeyed changes over the animation. */
  readonly pose?: { angles: Float64Array; root?: Float64Array; relative?: boolean };
  /** Joint limits, 2 per bone (radians, NaN: none). */
  readonly limits?: Float64Array;
  /** ARAP pins' rest positions `[x0, y0, ...]`, image pixels (each takes the nearest deformation vertex). */
  readonly pins?: Float64Array;
  /** Cut strokes, kept as they came (image pixels). */
  readonly cuts?: Snapshot['cuts'];
  /** The pipeline switches to build with (set on the pipeline before the rig is asked for). */
  readonly settings?: Partial<PipelineSettings>;
  /** Pieces to hang on bones of other pieces, after the rig is built. */
  readonly attachments?: readonly SavedAttachment[];
  /** Changed depths of cut parts, `[x, y, layer]` per triangle. */
  readonly partLayers?: readonly SavedLayer[];
}

/** The snapshot of a freshly built rig, with a project's root, animation and pose when they fit its skeleton. */
function restoredSnapshot(picture: PictureInfo, rig: RigData, detail: number, restore: Restore | undefined, note: (s: string) => void): Snapshot {
  const base: Snapshot = { picture, rig, pose: [], detail };
  if (!restore) return base;
  const boneCount = rig.skeleton.bones.length >> 1;
  const joints = rig.skeleton.jointKinds.length;
  const rootJoint = restore.rootJoint !== undefined && restore.rootJoint < joints ? restore.rootJoint : undefined;
  const fits = (n: number) => n === boneCount;
  const animation = restore.animation && fits(restore.animation.boneCount) ? restore.animation : undefined;
  const pose: PoseEdit[] = restore.pose && fits(restore.pose.angles.length) ? [{ type: 'setPose', ...restore.pose }] : [];
  if ((restore.animation && !animation) || (restore.pose && pose.length === 0)) note(`the project's animation is for another skeleton (${restore.animation?.boneCount} bones, this one has ${boneCount}): left out`);
  return { ...base, rootJoint, animation, pose, ...restoredExtras(rig, rootJoint, restore) };
}

/** A project's joint limits (when they fit the skeleton), pins (on the nearest deformation vertices) and cuts. */
function restoredExtras(rig: RigData, rootJoint: number | undefined, restore: Restore): Pick<Snapshot, 'limits' | 'pins' | 'cuts'> {
  const out: { limits?: Float64Array; pins?: Int32Array; cuts?: Snapshot['cuts'] } = {};
  if (restore.limits && restore.limits.length === rig.skeleton.bones.length) out.limits = restore.limits;
  if (restore.cuts && restore.cuts.length > 0) out.cuts = restore.cuts;
  if (restore.pins && restore.pins.length >= 2) {
    try {
      out.pins = pinVertices(deformationOf(rig, rootJoint).mesh.vertices, restore.pins);
    } catch {
      // No deformation mesh, no pins: the editor says why when it next needs the mesh.
    }
  }
  return out;
}

/** The deformation vertex nearest each point `[x0, y0, ...]` (each vertex once). */
function pinVertices(vertices: Float64Array, points: Float64Array): Int32Array {
  const out: number[] = [];
  for (let i = 0; i + 1 < points.length; i += 2) {
    let best = -1, bestDistance = Infinity;
    for (let v = 0; v < vertices.length >> 1; v++) {
      const d = (vertices[2 * v] - points[i]) ** 2 + (vertices[2 * v + 1] - points[i + 1]) ** 2;
      if (d < bestDistance) (bestDistance = d), (best = v);
    }
    if (best >= 0 && !out.includes(best)) out.push(best);
  }
  return Int32Array.from(out);
}

/** Where the figure of a new animation turns: under the skeleton, at its horizontal middle (image pixels). */
function figurePivotOf(rig: RigData): [number, number] {
  const j = rig.skeleton.joints;
  let minX = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < j.length; i += 2) {
    minX = Math.min(minX, j[i]);
    maxX = Math.max(maxX, j[i]);
    maxY = Math.max(maxY, j[i + 1]);
  }
  return Number.isFinite(minX) ? [(minX + maxX) / 2, maxY] : [rig.width / 2, rig.height];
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
