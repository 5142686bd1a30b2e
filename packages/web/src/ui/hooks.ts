import { foldedTriangles } from '../../../core/src/export/foldedTriangles.ts';
import { rigCounts } from './chrome.ts';
import { toScreen } from '../render/view.ts';
import type { App } from './App.ts';

/** The editor's state as plain data, for end-to-end tests and the bench (`window.__hone`). */
export function installHooks(app: App): void {
  const ed = app.editor;
  const client = (x: number, y: number) => {
    const r = app.overlay.canvas.getBoundingClientRect();
    const p = toScreen(app.view, x, y);
    return { x: r.left + p.x, y: r.top + p.y };
  };
  const hooks = {
    get ready() {
      return ed.busy === 0 && !app.detailPending && ed.current.rig !== null;
    },
    get busy() {
      return ed.busy > 0 || app.detailPending;
    },
    get state() {
      return ed.state.name;
    },
    get tool() {
      return ed.tool;
    },
    get picture() {
      return ed.current.picture && { ...ed.current.picture, stroke: undefined };
    },
    get rig() {
      return ed.current.rig && rigCounts(ed.current.rig);
    },
    get pose() {
      return ed.current.pose.map((c) => {
        if (c.type === 'rotate') return { type: c.type, bone: c.bone, pivotJoint: c.pivotJoint, angleDeg: (c.angle * 180) / Math.PI, regionSize: c.region.length };
        if (c.type === 'ik') return { type: c.type, endJoint: c.endJoint, bones: Array.from(c.bones), target: [...c.target] };
        if (c.type === 'setPose') return { type: c.type, relative: !!c.relative, bones: c.angles.length };
        return { type: c.type, vertices: c.shape.length / 2 };
      });
    },
    /** Local angles per bone in degrees (the folded committed pose). */
    get anglesDeg() {
      const f = ed.folded();
      return f ? Array.from(f.angles, (a) => (a * 180) / Math.PI) : null;
    },
    /** The bone hierarchy in use: root joint, each joint's parent and bone (-1: none). */
    get hierarchy() {
      const d = ed.deformation();
      return d && { root: d.hierarchy.root, jointParent: Array.from(d.hierarchy.jointParent), jointBone: Array.from(d.hierarchy.jointBone) };
    },
    /** The deformation mesh's size. */
    get deformationMesh() {
      const d = ed.deformation();
      return d && { vertices: d.mesh.vertices.length / 2, triangles: d.mesh.triangles.length / 3, spacing: d.mesh.spacing };
    },
    get deformMode() {
      return ed.deformMode;
    },
    get selectedJoint() {
      return ed.selectedJoint;
    },
    get pins() {
      return Array.from(ed.current.pins ?? []);
    },
    get limitsDeg() {
      const l = ed.current.limits;
      return l ? Array.from(l, (a) => (a * 180) / Math.PI) : null;
    },
    /** Shown positions of deformation vertices (all when `ids` is omitted), image pixels. */
    deformed(ids?: number[]) {
      const v = ed.shown()?.deformed;
      if (!v) return null;
      const list = ids ?? Array.from({ length: v.length / 2 }, (_, i) => i);
      return list.map((i) => ({ x: v[2 * i], y: v[2 * i + 1] }));
    },
    /** How many deformation triangles are shown folded: their area has the other sign than at rest, or none. */
    foldedTriangles() {
      const d = ed.deformation();
      const v = ed.shown()?.deformed;
      if (!d || !v) return null;
      return foldedTriangles(d.mesh, v, Number.MIN_VALUE);
    },
    /** The shown deformation vertex nearest to image (x, y). */
    nearestVertex(x: number, y: number) {
      const v = ed.shown()?.deformed;
      if (!v) return -1;
      let best = -1, bd = Infinity;
      for (let i = 0; i < v.length / 2; i++) {
        const dd = (v[2 * i] - x) ** 2 + (v[2 * i + 1] - y) ** 2;
        if (dd < bd) { bd = dd; best = i; }
      }
      return best;
    },
    setDeformMode(mode: 'jointed' | 'smooth' | 'rigid') {
      ed.setDeformMode(mode);
    },
    get hoveredRegion() {
      return ed.hover ? Array.from(ed.hover.triangles) : null;
    },
    get hover() {
      const h = ed.hover;
      return h && { bone: h.bone, pivotJoint: h.pivotJoint, tipJoint: h.tipJoint, fallback: h.fallback, size: h.triangles.length };
    },
    get previewAngleDeg() {
      return ed.preview ? (ed.preview.angle * 180) / Math.PI : null;
    },
    get lastError() {
      return ed.lastError;
    },
    get errorText() {
      return app.errorText();
    },
    get layers() {
      return { ...app.layers };
    },
    get detail() {
      return ed.current.detail;
    },
    get undoCount() {
      return ed.doc.done.length;
    },
    get redoCount() {
      return ed.doc.undone.length;
    },
    get view() {
      return { ...app.view };
    },
    /** Posed joints in image pixels with their kinds, and the bones. */
    skeleton() {
      const rig = ed.current.rig;
      const points = ed.shown();
      if (!rig || !points) return null;
      const joints = [];
      for (let j = 0; j < rig.skeleton.jointKinds.length; j++) {
        joints.push({ x: points.joints[2 * j], y: points.joints[2 * j + 1], kind: rig.skeleton.jointKinds[j] });
      }
      return { joints, bones: Array.from(rig.skeleton.bones) };
    },
    /** Image pixels → client (page) coordinates, for simulated pointer events. */
    toClient: client,
    /** What a click at image (x, y) would pick, without changing anything. */
    pick(x: number, y: number) {
      const p = ed.pickAt({ x, y });
      return p && { bone: p.bone, pivotJoint: p.pivotJoint, tipJoint: p.tipJoint, fallback: p.fallback, triangles: Array.from(p.triangles) };
    },
    /** Script milliseconds per drawn frame (input handling + drawing), newest last. */
    frameTimes() {
      return app.stats.frames.slice();
    },
    resetFrameTimes() {
      app.stats.frames.length = 0;
    },
    setDetail(v: number) {
      app.setDetail(v);
    },
    /** The animation as plain JSON (null: none). */
    get animation() {
      const a = ed.current.animation;
      return a ? JSON.parse(JSON.stringify(a)) : null;
    },
    get time() {
      return ed.time;
    },
    get playing() {
      return ed.playing;
    },
    get selectedKey() {
      return ed.selectedKey;
    },
    get notice() {
      return ed.notice;
    },
    get autosaves() {
      return app.autosaves;
    },
    /** Export state: status, progress, and the last result's files (name, size, bytes as base64 for small checks). */
    get exportState() {
      const x = app.exporter;
      return { status: x.status, progress: { ...x.progress }, ms: x.lastMs, files: x.lastFiles.map((f) => ({ name: f.name, size: f.bytes.length })) };
    },
    setTime(t: number) {
      app.play(false);
      ed.setTime(t);
    },
    play(on: boolean) {
      app.play(on);
    },
    /** Screen positions (client px) of the timeline canvas's time `t` on row `row` (0: all keys). */
    timelinePoint(t: number, row = 0) {
      const c = document.getElementById('tl-canvas')!.getBoundingClientRect();
      const a = ed.current.animation;
      const duration = a?.duration ?? 2;
      return { x: c.left + 96 + (t / duration) * (c.width - 96 - 14), y: c.top + 18 + row * 16 + 8 };
    },
    setLayer(name: keyof typeof app.layers, on: boolean) {
      app.layers[name] = on;
      app.requestFrame();
    },
  };
  (window as unknown as { __hone: typeof hooks }).__hone = hooks;
}
