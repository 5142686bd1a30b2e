import { Editor } from '../editor/Editor.ts';
import { toEditorError } from '../editor/PipelineService.ts';
import type { PictureInfo, RigData } from '../model/types.ts';
import type { TriMesh } from '../../../core/src/types.ts';
import type { DeformMode } from '../model/deformation.ts';
import { bindPoints, placePoints } from '../model/barycentric.ts';
import { GlRenderer, type TextureSource } from '../render/GlRenderer.ts';
import { defaultLayers, drawOverlay, type Layers } from '../render/drawOverlay.ts';
import { makePlate, makeStrokeTexture } from '../render/textures.ts';
import { fitView, toImage, type View } from '../render/view.ts';
import { WorkerPipeline } from '../worker/WorkerPipeline.ts';
import { decodePicture } from './decodePicture.ts';
import { describeError } from './messages.ts';
import { actionOf, type Action } from './shortcuts.ts';
import { $, summaryOf, updateChrome } from './chrome.ts';
import type { Restore } from '../editor/Editor.ts';
import { onionSkinPoses } from '../../../core/src/animate/onionSkinPoses.ts';
import { drawGhost } from '../render/drawOverlay.ts';
import { hasAnyKey } from '../model/keys.ts';
import { Timeline } from './Timeline.ts';
import { ExportDialog } from './ExportDialog.ts';
import { installAutosave, isProjectFile, openProjectText, saveProjectFile } from './projectActions.ts';
import { drawSkeletonDraft } from '../tools/skeleton/drawSkeletonDraft.ts';
import { installSkeletonChrome } from '../tools/skeleton/skeletonChrome.ts';
import { installCutChrome } from '../tools/cut/cutChrome.ts';
import { installPiecesChrome } from '../tools/pieces/piecesChrome.ts';
import { triangleLayers } from '../tools/cut/triangleLayers.ts';
import { paintOrder, paintScratch, rankLayers, underRoot, type PaintScratch } from '../render/paintOrder.ts';
import { removeJoint, setRootEdit } from '../tools/skeleton/skeletonActions.ts';

const paper: [number, number, number] = [247, 245, 240];
const detailDebounceMs = 180;

/** Script time spent per frame (input handling + drawing), for the bench and the tests. */
export interface FrameStats {
  frames: number[];
}

/** The page: wires DOM events to the headless editor and draws it. */
export class App {
  readonly pipeline = new WorkerPipeline();
  readonly editor = new Editor(this.pipeline);
  readonly renderer: GlRenderer;
  readonly overlay: CanvasRenderingContext2D;
  layers: Layers = { ...defaultLayers };
  view: View = fitView(800, 600, 1024, 768);
  dpr = 1;
  stats: FrameStats = { frames: [] };
  readonly bitmaps = new Map<number, ImageBitmap>();
  /** The file each picture came from (a project keeps PNG bytes as they are). */
  readonly sources = new Map<number, Blob>();
  readonly timeline: Timeline;
  readonly exporter: ExportDialog;
  /** Off until the start-up restore is done, so the sample never overwrites an autosave. */
  autosaveEnabled = false;
  autosaves = 0;
  /** Opens the bundled sample (set by main.ts). */
  openSample: () => Promise<void> = async () => {};
  private playClock: number | null = null;
  private shownRig: RigData | null = null;
  private axisBinding: Float64Array | null = null;
  private plates = new WeakMap<RigData, TextureSource | null>();
  private frameRequested = false;
  private pendingScript = 0;
  private detailTimer: ReturnType<typeof setTimeout> | undefined;
  errorWhat = '';

  constructor() {
    this.renderer = new GlRenderer($<HTMLCanvasElement>('gl'));
    this.overlay = $<HTMLCanvasElement>('overlay').getContext('2d')!;
    this.editor.subscribe(() => this.requestFrame());
    this.timeline = new Timeline(this.editor);
    this.timeline.onPlay = (on) => this.play(on);
    this.exporter = new ExportDialog(this.editor, (id) => this.bitmaps.get(id));
    installAutosave(this);
    this.bindPointer();
    this.bindChrome();
    this.bindFiles();
    installSkeletonChrome(this);
    installCutChrome(this);
    installPiecesChrome(this);
    new ResizeObserver(() => this.resize()).observe($('stage'));
    this.resize();
  }

  // ---- opening pictures -------------------------------------------------------------------

  /** Opens a picture file (also the bundled sample); failures are shown and leave the document as it was. */
  async openBlob(blob: Blob, name: string, kind: PictureInfo['kind'] = 'file', restore?: Restore): Promise<boolean> {
    if (!restore && blob.size > 0 && (await isProjectFile(blob, name))) return openProjectText(this, await blob.text(), name);
    this.errorWhat = `“${name}”`;
    this.play(false);
    let bitmap: ImageBitmap;
    this.editor.busy++;
    this.requestFrame();
    try {
      bitmap = await decodePicture(blob, name, this.renderer.maxTextureSize);
      const id = this.editor.newPictureId();
      this.bitmaps.set(id, bitmap);
      this.sources.set(id, blob);
      await this.pipeline.register(id, bitmap);
      this.editor.busy--;
      if (restore) this.editor.time = 0;
      return await this.editor.openPicture({ id, name, width: bitmap.width, height: bitmap.height, kind }, restore);
    } catch (e) {
      this.editor.busy--;
      this.editor.fail(toEditorError(e));
      return false;
    }
  }

  // ---- drawing ----------------------------------------------------------------------------

  requestFrame(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      const t0 = performance.now();
      this.draw();
      this.stats.frames.push(performance.now() - t0 + this.pendingScript);
      if (this.stats.frames.length > 2000) this.stats.frames.splice(0, 1000);
      this.pendingScript = 0;
    });
  }

  private draw(): void {
    const s = this.editor.current;
    const rig = s.rig;
    if (rig !== this.shownRig) this.showRig(rig, s.picture);
    else if (rig && this.editor.partLayers() !== this.shownLayers) this.showDepth(rig);
    const frame = s.picture ?? (rig ? rig : null);
    const ed = this.editor;
    const points = ed.shown();
    const shownVertices = points?.deformed ?? (rig ? rig.mesh.vertices : null);
    if (this.painted && shownVertices?.length === this.painted.mesh.vertices.length) this.paint(this.painted, shownVertices, points?.root);
    this.renderer.draw(this.view, this.dpr, frame, shownVertices, paper);
    const axisPoints = rig && points && this.layers.axis && this.axisBinding
      ? placePoints(rig.mesh, this.axisBinding, rig.axis.vertices, points.vertices)
      : null;
    const d = ed.deformation();
    drawOverlay(this.overlay, this.view, this.dpr, {
      rig, points, axisPoints, layers: this.layers,
      hover: ed.hover, angle: ed.preview?.angle ?? null, stroke: ed.stroke,
      root: d ? d.hierarchy.root : null,
      selectedJoint: ed.selectedJoint,
      hoverJoint: ed.tool === 'ik' || ed.tool === 'skeleton' ? ed.hoverJoint : null,
      ikTarget: ed.draft?.type === 'ik' ? ed.draft.target : null,
      pins: ed.tool === 'arap' ? ed.current.pins ?? null : null,
      handle: ed.arapHandle,
    });
    if (rig && ed.skeletonDraft) drawSkeletonDraft(this.overlay, this.view, this.dpr, rig, ed.skeletonDraft);
    this.drawOnion();
    updateChrome(this);
    this.timeline.update();
  }

  /** Faint outlines of the keyed poses before and after the current time (not while playing). */
  private drawOnion(): void {
    const ed = this.editor;
    const s = ed.current;
    if (!this.timeline.onion || ed.playing || !s.rig || !hasAnyKey(s.animation)) return;
    const onion = onionSkinPoses(s.animation, ed.time);
    // The keyed poses with their IK targets and pins re-solved, as playback shows them.
    const previous = onion.previousTime !== undefined && ed.keyedPointsAt(onion.previousTime);
    const next = onion.nextTime !== undefined && ed.keyedPointsAt(onion.nextTime);
    if (previous) drawGhost(this.overlay, this.view, this.dpr, s.rig, previous, 'rgba(244, 162, 97, 0.75)');
    if (next) drawGhost(this.overlay, this.view, this.dpr, s.rig, next, 'rgba(58, 134, 255, 0.6)');
  }

  /** Starts or stops playback: the time advances with the clock, wrapping when the animation loops. */
  play(on: boolean): void {
    const ed = this.editor;
    const a = ed.current.animation;
    if (on && (!a || !hasAnyKey(a))) return;
    if (on && !a!.loop && ed.time >= a!.duration) ed.time = 0;
    ed.setPlaying(on);
    if (!on) {
      if (this.playClock !== null) cancelAnimationFrame(this.playClock);
      this.playClock = null;
      return;
    }
    let last = performance.now();
    const tick = (now: number) => {
      const anim = ed.current.animation;
      if (!ed.playing || !anim) return this.play(false);
      const t = ed.time + (now - last) / 1000;
      last = now;
      if (t >= anim.duration && !anim.loop) {
        ed.setTime(anim.duration);
        return this.play(false);
      }
      ed.setTime(t >= anim.duration ? t % anim.duration : t);
      this.playClock = requestAnimationFrame(tick);
    };
    this.playClock = requestAnimationFrame(tick);
  }

  /** Steps the timeline by whole frames. */
  stepFrame(frames: number): void {
    const a = this.editor.current.animation;
    if (!a) return;
    this.play(false);
    const f = Math.round(this.editor.time * a.fps) + frames;
    const count = Math.round(a.duration * a.fps) + (a.loop ? 0 : 1);
    this.editor.setTime((((f % count) + count) % count) / a.fps);
  }

  /** Depth of the rig's parts (cut parts in front, Bring to front / Send back) last given to the renderer. */
  private shownLayers: Int32Array | null = null;

  /** The mesh the picture is drawn on, its triangles' depth layers and scratch for ordering them each frame. */
  private painted: { mesh: TriMesh; layerOf: Int32Array; reference: Float64Array; scratch: PaintScratch } | null = null;

  /** The picture is mapped on the refined deformation mesh (the CDT itself if that cannot be built), drawn in depth order. */
  private showDepth(rig: RigData): void {
    const d = this.editor.deformation();
    const mesh = d ? d.mesh : rig.mesh;
    this.shownLayers = this.editor.partLayers();
    this.renderer.setMesh(mesh.vertices, mesh.triangles, rig.width, rig.height);
    const layerOf = rankLayers(triangleLayers(mesh, this.shownLayers));
    this.painted = { mesh, layerOf, reference: new Float64Array(mesh.vertices.length), scratch: paintScratch(layerOf.length) };
  }

  /** Orders the triangles for this frame as the export does (`paintOrder`): by layer, then the most moved on top. */
  private paint(painted: NonNullable<App['painted']>, posed: Float64Array, root: Float64Array | undefined): void {
    const { mesh, layerOf, reference, scratch } = painted;
    this.renderer.setOrder(paintOrder(layerOf, underRoot(mesh.vertices, root, reference), posed, mesh.triangles, scratch));
  }

  /** A new rig (or picture) is shown: mesh, texture and plate change. */
  private showRig(rig: RigData | null, picture: PictureInfo | null): void {
    this.shownRig = rig;
    this.fit();
    if (!rig || !picture) {
      this.renderer.clearMesh();
      this.painted = null;
      this.renderer.setTextures(null, null);
      this.axisBinding = null;
      return;
    }
    // The picture is mapped on the refined deformation mesh (the CDT itself if that cannot be built).
    this.showDepth(rig);
    this.axisBinding = bindPoints(rig.mesh, rig.axis.vertices, rig.axis.vertexTriangles);
    if (picture.kind === 'stroke') {
      let tex = this.plates.get(rig);
      if (!tex) this.plates.set(rig, (tex = makeStrokeTexture(rig)));
      this.renderer.setTextures(tex, null);
    } else {
      const bitmap = this.bitmaps.get(picture.id) ?? null;
      if (!this.plates.has(rig)) this.plates.set(rig, bitmap ? makePlate(bitmap, rig, this.pipeline.fillOf(rig)) : null);
      this.renderer.setTextures(bitmap, this.plates.get(rig) ?? null);
    }
  }

  private resize(): void {
    const stage = $('stage');
    this.dpr = window.devicePixelRatio || 1;
    for (const c of [this.renderer.canvas, this.overlay.canvas]) {
      c.width = Math.max(1, Math.round(stage.clientWidth * this.dpr));
      c.height = Math.max(1, Math.round(stage.clientHeight * this.dpr));
    }
    this.fit();
    this.requestFrame();
  }

  private fit(): void {
    const frame = this.editor.current.picture ?? { width: 1024, height: 768 };
    const stage = $('stage');
    this.view = fitView(stage.clientWidth, stage.clientHeight, frame.width, frame.height);
    this.editor.grabRadius = 12 / this.view.scale; // 12 CSS pixels
  }

  // ---- input ------------------------------------------------------------------------------

  private bindPointer(): void {
    const el = this.overlay.canvas;
    const at = (e: PointerEvent) => {
      const r = el.getBoundingClientRect();
      return toImage(this.view, e.clientX - r.left, e.clientY - r.top);
    };
    const timed = (fn: () => void) => {
      const t0 = performance.now();
      fn();
      this.pendingScript += performance.now() - t0;
    };
    el.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      el.setPointerCapture(e.pointerId);
      timed(() => this.editor.pointerDown(at(e)));
    });
    el.addEventListener('pointermove', (e) => timed(() => this.editor.pointerMove(at(e))));
    el.addEventListener('pointerup', (e) => timed(() => this.editor.pointerUp(at(e))));
    el.addEventListener('pointercancel', () => this.editor.cancel());
    el.addEventListener('pointerleave', () => this.editor.pointerLeave());
    window.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement && (e.target.type === 'text' || e.target.type === 'number')) return;
      if (e.target instanceof HTMLSelectElement) return;
      const action = actionOf(e);
      if (!action) return;
      e.preventDefault();
      this.run(action);
    });
  }

  /** Runs a toolbar or keyboard action. */
  run(action: Action): void {
    const ed = this.editor;
    switch (action) {
      case 'undo': ed.undo(); break;
      case 'redo': ed.redo(); break;
      case 'reset': ed.resetPose(); break;
      case 'open': $<HTMLInputElement>('file').click(); break;
      case 'tool-pose': ed.setTool('pose'); break;
      case 'tool-pen': ed.setTool('pen'); break;
      case 'tool-ik': ed.setTool('ik'); break;
      case 'tool-arap': ed.setTool('arap'); break;
      case 'tool-skeleton': ed.setTool('skeleton'); break;
      case 'tool-cut': ed.setTool('cut'); break;
      case 'part-front': ed.movePartDepth(1); break;
      case 'part-back': ed.movePartDepth(-1); break;
      case 'set-root': if (ed.selectedJoint !== null) {
        const j = ed.selectedJoint;
        if (ed.tool === 'skeleton') ed.skeletonAction((ctx) => setRootEdit(ctx, j));
        else ed.setRoot(j);
      } break;
      case 'toggle-rigid': ed.setDeformMode(ed.deformMode === 'jointed' ? 'smooth' : ed.deformMode === 'smooth' ? 'rigid' : 'jointed'); break;
      case 'cancel': if (this.exporter.job) this.exporter.cancel(); ed.cancel(); ed.lastError = null; this.requestFrame(); break;
      case 'play': this.play(!ed.playing); break;
      case 'loop': ed.setTiming({ loop: !(ed.current.animation?.loop ?? true) }); break;
      case 'set-key': ed.setKey(); break;
      case 'delete-key': if (ed.tool === 'skeleton' && ed.selectedJoint !== null) {
        const j = ed.selectedJoint;
        ed.skeletonAction((ctx) => removeJoint(ctx, j));
      } else ed.deleteKey(); break;
      case 'frame-back': this.stepFrame(-1); break;
      case 'frame-next': this.stepFrame(1); break;
      case 'save': void saveProjectFile(this); break;
      case 'export': this.exporter.show(); break;
      case 'detail-down': this.setDetail(ed.current.detail - 0.1); break;
      case 'detail-up': this.setDetail(ed.current.detail + 0.1); break;
      default: {
        const layer = action.slice('layer-'.length) as keyof Layers;
        this.layers[layer] = !this.layers[layer];
        this.requestFrame();
      }
    }
  }

  /** "New": forgets the autosave and opens the sample. */
  async newSample(): Promise<void> {
    this.play(false);
    const { clearWork } = await import('../project/autosave.ts');
    await clearWork().catch(() => {});
    await this.openSample();
  }

  /** Sets the detail slider and re-runs the pipeline once the slider rests (stale results are dropped). */
  setDetail(value: number, debounceMs = 0): void {
    const v = Math.round(Math.min(1, Math.max(0, value)) * 100) / 100;
    $<HTMLInputElement>('detail').value = String(v);
    $('detail-value').textContent = `${Math.round(v * 100)}%`;
    clearTimeout(this.detailTimer);
    this.detailTimer = setTimeout(() => {
      this.detailTimer = undefined;
      this.errorWhat = 'this picture';
      void this.editor.setDetail(v);
    }, debounceMs);
  }

  /** Sets the selected joint's limits from the panel's two fields (degrees; empty: no bound). */
  private applyLimit(): void {
    const j = this.editor.selectedJoint;
    if (j === null) return;
    const read = (id: string) => {
      const text = $<HTMLInputElement>(id).value.trim();
      return text === '' ? NaN : (Number(text) * Math.PI) / 180;
    };
    let min = read('limit-min');
    let max = read('limit-max');
    if (min > max) [min, max] = [max, min];
    this.editor.setJointLimit(j, min, max);
  }

  get detailPending(): boolean {
    return this.detailTimer !== undefined;
  }

  private bindChrome(): void {
    const click = (id: string, action: Action) => $(id).addEventListener('click', () => this.run(action));
    click('open', 'open');
    click('save', 'save');
    click('export', 'export');
    $('new').addEventListener('click', () => void this.newSample());
    click('tool-pose', 'tool-pose');
    click('tool-pen', 'tool-pen');
    click('tool-ik', 'tool-ik');
    click('tool-arap', 'tool-arap');
    click('set-root', 'set-root');
    $('default-root').addEventListener('click', () => this.editor.setRoot(undefined));
    $('deform').addEventListener('change', () => this.editor.setDeformMode($<HTMLSelectElement>('deform').value as DeformMode));
    for (const id of ['limit-min', 'limit-max']) $(id).addEventListener('change', () => this.applyLimit());
    $('limit-clear').addEventListener('click', () => {
      const j = this.editor.selectedJoint;
      if (j !== null) this.editor.setJointLimit(j, NaN, NaN);
    });
    click('undo', 'undo');
    click('redo', 'redo');
    click('reset', 'reset');
    for (const layer of Object.keys(this.layers) as (keyof Layers)[]) {
      const box = $<HTMLInputElement>(`layer-${layer}`);
      box.addEventListener('change', () => {
        this.layers[layer] = box.checked;
        this.requestFrame();
      });
    }
    const slider = $<HTMLInputElement>('detail');
    slider.addEventListener('input', () => this.setDetail(Number(slider.value), detailDebounceMs));
    $('error-close').addEventListener('click', () => this.run('cancel'));
  }

  private bindFiles(): void {
    const input = $<HTMLInputElement>('file');
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      input.value = '';
      if (file) void this.openBlob(file, file.name);
    });
    const drop = $('drop');
    window.addEventListener('dragover', (e) => {
      e.preventDefault();
      drop.hidden = false;
    });
    window.addEventListener('dragleave', (e) => {
      if (!e.relatedTarget) drop.hidden = true;
    });
    window.addEventListener('drop', (e) => {
      e.preventDefault();
      drop.hidden = true;
      const file = e.dataTransfer?.files[0];
      if (file) void this.openBlob(file, file.name);
    });
    window.addEventListener('paste', (e) => {
      const file = [...(e.clipboardData?.files ?? [])][0];
      if (!file) return;
      e.preventDefault();
      void this.openBlob(file, file.name || 'pasted picture');
    });
  }

  /** The status line's rig summary. */
  summary(): string {
    return summaryOf(this.editor.current.rig, this.editor.current.picture);
  }

  /** The error sentence shown in the page, or ''. */
  errorText(): string {
    const e = this.editor.lastError;
    return e ? describeError(e, this.errorWhat || 'the picture') : '';
  }
}
