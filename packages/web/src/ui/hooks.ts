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
      return ed.current.pose.map((c) => ({ bone: c.bone, pivotJoint: c.pivotJoint, angleDeg: (c.angle * 180) / Math.PI, regionSize: c.region.length }));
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
    setLayer(name: keyof typeof app.layers, on: boolean) {
      app.layers[name] = on;
      app.requestFrame();
    },
  };
  (window as unknown as { __hone: typeof hooks }).__hone = hooks;
}
