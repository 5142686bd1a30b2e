import { beforeEach, describe, expect, it } from 'vitest';
import { Editor } from '../src/editor/Editor.ts';
import type { ArapCommand, IKCommand } from '../src/model/types.ts';
import { crossStroke, strokePipeline } from './helpers/strokePipeline.ts';
import { foldedTriangles } from '../../core/src/export/foldedTriangles.ts';

const flush = () => new Promise((r) => setTimeout(r, 0));

/** The joint nearest to (x, y) in the shown pose. */
function jointNear(ed: Editor, x: number, y: number): number {
  const j = ed.shown()!.joints;
  let best = 0;
  for (let i = 1; i < j.length / 2; i++) if (Math.hypot(j[2 * i] - x, j[2 * i + 1] - y) < Math.hypot(j[2 * best] - x, j[2 * best + 1] - y)) best = i;
  return best;
}

function drag(ed: Editor, from: { x: number; y: number }, to: { x: number; y: number }, steps = 8) {
  ed.pointerMove(from);
  ed.pointerDown(from);
  for (let k = 1; k <= steps; k++) ed.pointerMove({ x: from.x + ((to.x - from.x) * k) / steps, y: from.y + ((to.y - from.y) * k) / steps });
  ed.pointerUp(to);
}

/** ARAP on the cross: two pins (left, top), then the right arm's end dragged 60 px down. Shapes before and after, the pins, the handle, the edit. */
function arapDragOnCross(ed: Editor) {
  ed.setTool('arap');
  const v0 = ed.shown()!.deformed.slice();
  for (const p of [{ x: 160, y: 300 }, { x: 300, y: 160 }]) {
    ed.pointerDown(p);
    ed.pointerUp(p);
  }
  const pins = Array.from(ed.current.pins!);
  const from = { x: 440, y: 300 };
  drag(ed, from, { x: 430, y: 360 });
  const edit = ed.current.pose[ed.current.pose.length - 1] as ArapCommand;
  const v1 = ed.posed()!.deformed;
  // The handle: the vertex nearest the press.
  let handle = 0;
  for (let i = 0; i < v0.length / 2; i++) if (Math.hypot(v0[2 * i] - from.x, v0[2 * i + 1] - from.y) < Math.hypot(v0[2 * handle] - from.x, v0[2 * handle + 1] - from.y)) handle = i;
  return { v0, v1, pins, handle, edit };
}

/** After `arapDragOnCross`: a Pose drag near the handle (which must pick a part); how far the handle then moved. */
function turnNearHandle(ed: Editor, v1: Float64Array, handle: number): number {
  ed.setTool('pose');
  const beforeTurn = v1.slice();
  const grab = { x: v1[2 * handle] - 30, y: v1[2 * handle + 1] - 10 };
  expect(ed.pickAt(grab)).not.toBeNull();
  drag(ed, grab, { x: grab.x + 20, y: grab.y - 60 });
  return Math.hypot(ed.posed()!.deformed[2 * handle] - beforeTurn[2 * handle], ed.posed()!.deformed[2 * handle + 1] - beforeTurn[2 * handle + 1]);
}

describe('deformation in the editor (the cross)', () => {
  let ed: Editor;
  let tip: number;
  let centre: { x: number; y: number };
  beforeEach(async () => {
    ed = new Editor(strokePipeline());
    ed.setDeformMode('smooth'); // these tests pin the smooth skinning; the default is the jointed skin (tested below)
    await ed.openStroke(crossStroke());
    await flush();
    tip = jointNear(ed, 470, 300);
    const d = ed.deformation()!;
    const c = d.hierarchy.jointParent[tip]; // the arm's base: a branch joint
    centre = { x: ed.posed()!.joints[2 * c], y: ed.posed()!.joints[2 * c + 1] };
  });

  it('renders on a refined mesh whose first vertices are the CDT’s', () => {
    const d = ed.deformation()!;
    const rig = ed.current.rig!;
    expect(d.mesh.vertices.length).toBeGreaterThan(rig.mesh.vertices.length * 2);
    // At rest the skinned CDT vertices are the CDT's own (up to the float32 weights' rounding).
    const posed = ed.posed()!.vertices;
    expect(posed.length).toBe(rig.mesh.vertices.length);
    for (let i = 0; i < posed.length; i++) expect(Math.abs(posed[i] - rig.mesh.vertices[i])).toBeLessThan(1e-4);
  });

  it('IK: dragging the arm’s end joint brings it to the target; undo takes it back', () => {
    ed.setTool('ik');
    const j = ed.posed()!.joints;
    const from = { x: j[2 * tip], y: j[2 * tip + 1] };
    const r = Math.hypot(from.x - centre.x, from.y - centre.y);
    const a = Math.atan2(from.y - centre.y, from.x - centre.x) + Math.PI / 6;
    const to = { x: centre.x + r * Math.cos(a), y: centre.y + r * Math.sin(a) };
    drag(ed, from, to);
    expect(ed.state.name).toBe('ik.idle');
    const edit = ed.current.pose[0] as IKCommand;
    expect(edit.type).toBe('ik');
    const now = ed.posed()!.joints;
    expect(Math.hypot(now[2 * tip] - to.x, now[2 * tip + 1] - to.y)).toBeLessThan(0.5);
    ed.undo();
    expect(ed.current.pose).toHaveLength(0);
    expect(ed.posed()!.joints[2 * tip]).toBeCloseTo(from.x, 9);
  });

  it('joint limits stored in the document bound what IK can do (undoable)', () => {
    ed.setJointLimit(tip, -0.1, 0.1);
    const bone = ed.deformation()!.hierarchy.jointBone[tip];
    expect(ed.current.limits![2 * bone]).toBe(-0.1);
    ed.setTool('ik');
    const j = ed.posed()!.joints;
    drag(ed, { x: j[2 * tip], y: j[2 * tip + 1] }, { x: centre.x, y: centre.y + 170 });
    expect(Math.abs(ed.folded()!.angles[bone])).toBeLessThanOrEqual(0.1 + 1e-12);
    ed.undo();
    ed.undo();
    expect(ed.current.limits).toBeUndefined();
  });

  it('ARAP: pins hold exactly, the dragged vertex follows the pointer, the shape is one undoable edit', () => {
    const { v0, v1, pins, handle, edit } = arapDragOnCross(ed);
    expect(pins).toHaveLength(2);
    expect(edit.type).toBe('arap');
    for (const p of pins) {
      expect(v1[2 * p]).toBeCloseTo(v0[2 * p], 9);
      expect(v1[2 * p + 1]).toBeCloseTo(v0[2 * p + 1], 9);
    }
    // The handle (nearest vertex to the press) moved by the drag.
    expect(v1[2 * handle + 1] - v0[2 * handle + 1]).toBeCloseTo(60, 6);
    // FK after ARAP composes: the bent arm turns with its bone.
    expect(turnNearHandle(ed, v1, handle)).toBeGreaterThan(5);
    expect(ed.current.pose).toHaveLength(2);
    ed.undo();
    ed.undo();
    expect(Array.from(ed.posed()!.deformed)).toEqual(Array.from(v0)); // bit for bit: the same cached rest pose
  });

  it('a click selects a joint; set root re-hangs the hierarchy and clears the pose; undo brings both back', () => {
    drag(ed, { x: 420, y: 300 }, { x: 420, y: 360 });
    expect(ed.current.pose).toHaveLength(1);
    const j = ed.posed()!.joints;
    const top = jointNear(ed, 300, 150);
    ed.pointerDown({ x: j[2 * top] + 1, y: j[2 * top + 1] + 8 });
    ed.pointerUp({ x: j[2 * top] + 1, y: j[2 * top + 1] + 8 });
    expect(ed.selectedJoint).toBe(top);
    const oldRoot = ed.deformation()!.hierarchy.root;
    ed.setRoot(top);
    expect(ed.deformation()!.hierarchy.root).toBe(top);
    expect(ed.current.pose).toHaveLength(0);
    ed.undo();
    expect(ed.deformation()!.hierarchy.root).toBe(oldRoot);
    expect(ed.current.pose).toHaveLength(1);
  });
});

describe('the jointed skin, the editor default (the cross)', () => {
  it('an FK drag on the arm: the arm’s tip follows its bone exactly, and the seam stays whole where rigid parts tear', async () => {
    const ed = new Editor(strokePipeline());
    expect(ed.deformMode).toBe('jointed');
    await ed.openStroke(crossStroke());
    await flush();
    const tip = jointNear(ed, 470, 300);
    const d = ed.deformation()!;
    expect(d.jointedSkin).not.toBeNull();
    const j = ed.posed()!.joints;
    const from = { x: (j[2 * tip] + j[2 * d.hierarchy.jointParent[tip]]) / 2, y: (j[2 * tip + 1] + j[2 * d.hierarchy.jointParent[tip] + 1]) / 2 };
    drag(ed, from, { x: from.x, y: from.y + 60 });
    expect(ed.current.pose.length).toBe(1);
    // The rest vertex nearest the tip joint, where the posed tip joint now is: jointed keeps it on its bone.
    const rest = d.mesh.vertices;
    let v = 0;
    for (let u = 1; u < rest.length >> 1; u++) if (Math.hypot(rest[2 * u] - j[2 * tip], rest[2 * u + 1] - j[2 * tip + 1]) < Math.hypot(rest[2 * v] - j[2 * tip], rest[2 * v + 1] - j[2 * tip + 1])) v = u;
    const offset = (mode: 'jointed' | 'smooth' | 'rigid') => {
      ed.setDeformMode(mode);
      const shown = ed.shown()!;
      const restOffset = Math.hypot(rest[2 * v] - j[2 * tip], rest[2 * v + 1] - j[2 * tip + 1]);
      return Math.abs(Math.hypot(shown.deformed[2 * v] - shown.joints[2 * tip], shown.deformed[2 * v + 1] - shown.joints[2 * tip + 1]) - restOffset);
    };
    expect(offset('jointed')).toBeLessThan(1e-6);
    // The seam between the arm and the body stays whole: no posed edge of the jointed mesh is stretched 3×, where the rigid one's are.
    const stretch = (mode: 'jointed' | 'rigid') => {
      ed.setDeformMode(mode);
      const p = ed.shown()!.deformed;
      let worst = 0;
      const t = d.mesh.triangles;
      for (let e = 0; e < t.length; e++) {
        const [a, b] = [t[e], t[e % 3 === 2 ? e - 2 : e + 1]];
        worst = Math.max(worst, Math.hypot(p[2 * a] - p[2 * b], p[2 * a + 1] - p[2 * b + 1]) / Math.hypot(rest[2 * a] - rest[2 * b], rest[2 * a + 1] - rest[2 * b + 1]));
      }
      return worst;
    };
    expect(stretch('jointed')).toBeLessThan(3);
    expect(stretch('rigid')).toBeGreaterThan(3);
  });
});

describe('ARAP edits under the jointed default (the cross)', () => {
  it('the edited shape is shown as dragged (pins exact, the handle on the pointer), a later FK turn carries it, undo restores rest', async () => {
    const ed = new Editor(strokePipeline());
    await ed.openStroke(crossStroke());
    await flush();
    expect(ed.deformMode).toBe('jointed');
    const { v0, v1, pins, handle, edit } = arapDragOnCross(ed);
    expect(edit.type).toBe('arap');
    // The jointed pose of the sculpted rest is the edit's shape (sculptJointedRest), to rounding.
    for (let i = 0; i < v1.length; i++) expect(Math.abs(v1[i] - edit.shape[i])).toBeLessThan(1e-6);
    for (const p of pins) expect(Math.hypot(v1[2 * p] - v0[2 * p], v1[2 * p + 1] - v0[2 * p + 1])).toBeLessThan(1e-6);
    expect(v1[2 * handle + 1] - v0[2 * handle + 1]).toBeCloseTo(60, 6);
    expect(turnNearHandle(ed, v1, handle)).toBeGreaterThan(5);
    expect(ed.current.pose).toHaveLength(2);
    ed.undo();
    ed.undo();
    expect(Array.from(ed.posed()!.deformed)).toEqual(Array.from(v0));
  });
});

describe('an ARAP drag in progress (the cross)', () => {
  it('each frame shows the solved shape, the bones where they were, and the release commits what the last frame showed (jointed and smooth)', async () => {
    for (const mode of ['jointed', 'smooth'] as const) {
      const ed = new Editor(strokePipeline());
      ed.setDeformMode(mode);
      await ed.openStroke(crossStroke());
      await flush();
      ed.setTool('arap');
      const joints = ed.shown()!.joints.slice();
      const from = { x: 440, y: 300 };
      ed.pointerMove(from);
      ed.pointerDown(from);
      ed.pointerMove({ x: 436, y: 330 });
      ed.pointerMove({ x: 430, y: 360 });
      const draft = ed.draft;
      expect(draft?.type, mode).toBe('arap');
      const frame = ed.shown()!;
      expect(frame.deformed, mode).toBe((draft as ArapCommand).shape);
      expect(Array.from(frame.joints), mode).toEqual(Array.from(joints));
      const last = frame.deformed.slice();
      ed.pointerUp({ x: 430, y: 360 });
      const committed = ed.posed()!.deformed;
      let worst = 0;
      for (let i = 0; i < last.length; i++) worst = Math.max(worst, Math.abs(committed[i] - last[i]));
      expect(worst, mode).toBeLessThan(1e-4); // smooth: 1.3e-5 px, the blended transforms inverted and applied again
    }
  });
});

describe('an ARAP drag that folds the mesh (the cross)', () => {
  it('shows fewer folded triangles than ARAP alone gives for the same pins and handle, the pins and the handle exact', async () => {
    const { precomputeArap } = await import('../../core/src/arap/precomputeArap.ts');
    const { solveArap } = await import('../../core/src/arap/solveArap.ts');
    const ed = new Editor(strokePipeline());
    await ed.openStroke(crossStroke());
    await flush();
    ed.setTool('arap');
    for (const p of [{ x: 160, y: 300 }, { x: 300, y: 160 }]) {
      ed.pointerDown(p);
      ed.pointerUp(p);
    }
    const rest = ed.shown()!.deformed.slice();
    const d = ed.deformation()!;
    const from = { x: 440, y: 300 };
    let handle = 0;
    for (let i = 0; i < rest.length / 2; i++) if (Math.hypot(rest[2 * i] - from.x, rest[2 * i + 1] - from.y) < Math.hypot(rest[2 * handle] - from.x, rest[2 * handle + 1] - from.y)) handle = i;
    const to = { x: 300, y: 290 };
    drag(ed, from, to, 12);
    const shown = ed.posed()!.deformed;
    const pins = [...Array.from(ed.current.pins!), handle];
    const targets = new Float64Array(2 * pins.length);
    pins.forEach((v, k) => targets.set([rest[2 * v], rest[2 * v + 1]], 2 * k));
    targets.set([to.x + rest[2 * handle] - from.x, to.y + rest[2 * handle + 1] - from.y], targets.length - 2);
    const alone = solveArap(precomputeArap({ vertices: rest, triangles: d.mesh.triangles, neighbors: d.mesh.neighbors }, Int32Array.from(pins)), targets);
    const folded = (p: Float64Array) => foldedTriangles(d.mesh, p, Number.MIN_VALUE);
    const [before, after] = [folded(alone), folded(shown)];
    console.log(`cross, right arm tip dragged across the body under two pins: ARAP alone folds ${before} triangles, the editor shows ${after}`);
    expect(before).toBeGreaterThan(0);
    expect(after).toBeLessThan(before);
    for (const v of pins) expect(Math.hypot(shown[2 * v] - alone[2 * v], shown[2 * v + 1] - alone[2 * v + 1])).toBeLessThan(1e-6);
  });
});
