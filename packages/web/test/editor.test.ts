import { beforeEach, describe, expect, it } from 'vitest';
import { Editor, strokeFrame } from '../src/editor/Editor.ts';
import type { PipelineService } from '../src/editor/PipelineService.ts';
import type { RigData, RotateCommand } from '../src/model/types.ts';
import { triangleAt } from '../src/model/barycentric.ts';
import { crossStroke, strokePipeline } from './helpers/strokePipeline.ts';

const flush = () => new Promise((r) => setTimeout(r, 0));

/** Draws the cross with the pen tool through simulated pointer events and waits for its rig. */
async function drawCross(ed: Editor): Promise<void> {
  ed.setTool('pen');
  const s = crossStroke();
  ed.pointerDown({ x: s[0], y: s[1] });
  expect(ed.state.name).toBe('pen.drawing');
  for (let i = 2; i < s.length; i += 2) ed.pointerMove({ x: s[i], y: s[i + 1] });
  ed.pointerUp({ x: s[0], y: s[1] + 0.5 });
  expect(ed.state.name).toBe('pen.idle');
  await flush();
  ed.setTool('pose');
}

/** Ids of the vertices that moved between two vertex arrays by more than `eps` pixels. */
function moved(a: Float64Array, b: Float64Array, eps = 1e-6): number[] {
  const out: number[] = [];
  for (let v = 0; v < a.length / 2; v++) if (Math.hypot(a[2 * v] - b[2 * v], a[2 * v + 1] - b[2 * v + 1]) > eps) out.push(v);
  return out;
}

describe('editor tools, headless', () => {
  let ed: Editor;
  beforeEach(async () => {
    ed = new Editor(strokePipeline());
    ed.setDeformMode('smooth'); // these tests pin the smooth skinning; the default is the jointed skin (tested below)
    await drawCross(ed);
  });

  it('the pen tool turns a drawn outline into a rig with four limb ends', () => {
    const rig = ed.current.rig!;
    expect(rig.source).toBe('stroke');
    const ends = Array.from(rig.skeleton.jointKinds).filter((k) => k === 0).length;
    expect(ends).toBe(4);
    expect(ed.doc.done).toHaveLength(1);
    expect(ed.current.picture!.kind).toBe('stroke');
  });

  it('hovering the right arm highlights the right arm only, pivot at the centre', () => {
    ed.pointerMove({ x: 420, y: 300 });
    expect(ed.state.name).toBe('pose.hovering');
    const part = ed.hover!;
    const rig = ed.current.rig!;
    const j = rig.skeleton.joints;
    expect(Math.hypot(j[2 * part.pivotJoint] - 300, j[2 * part.pivotJoint + 1] - 300)).toBeLessThan(30);
    expect(j[2 * part.tipJoint]).toBeGreaterThan(420);
    // Every region triangle lies in the right arm (x beyond the body's centre square).
    for (const t of part.triangles) {
      const cx = [0, 1, 2].reduce((s, k) => s + rig.mesh.vertices[2 * rig.mesh.triangles[3 * t + k]], 0) / 3;
      expect(cx).toBeGreaterThan(300);
    }
    ed.pointerMove({ x: 10, y: 10 });
    expect(ed.state.name).toBe('pose.idle');
    expect(ed.hover).toBeNull();
  });

  it('dragging turns the part by the atan2 difference about the pivot; release keeps the pose', () => {
    const rest = ed.posed()!.vertices;
    ed.pointerMove({ x: 420, y: 300 });
    const part = ed.hover!;
    const pj = ed.posed()!.joints;
    const px = pj[2 * part.pivotJoint], py = pj[2 * part.pivotJoint + 1];
    ed.pointerDown({ x: 420, y: 300 });
    expect(ed.state.name).toBe('pose.rotating');
    const r = Math.hypot(420 - px, 300 - py);
    const expected = Math.PI / 3;
    const a0 = Math.atan2(300 - py, 420 - px);
    // Move in small steps (the angle is unwrapped along the way).
    for (let k = 1; k <= 10; k++) {
      const a = a0 + (expected * k) / 10;
      ed.pointerMove({ x: px + r * Math.cos(a), y: py + r * Math.sin(a) });
    }
    expect(ed.preview!.angle).toBeCloseTo(expected, 9);
    ed.pointerUp({ x: px + r * Math.cos(a0 + expected), y: py + r * Math.sin(a0 + expected) });
    expect(ed.state.name).toBe('pose.hovering');
    expect(ed.current.pose).toHaveLength(1);
    expect((ed.current.pose[0] as RotateCommand).angle).toBeCloseTo(expected, 9);
    const posed = ed.posed()!.vertices;
    const m = moved(rest, posed);
    expect(m.length).toBeGreaterThan(3);
    // Moved vertices are exactly the right arm's. Smooth skinning (deliberate change from the paper's rigid
    // turn): beyond the blend band (4.5 × the armpit's distance, about 127 px) they turn about the pivot with
    // their distance kept; inside it the blend pulls them in, never out.
    let beyond = 0;
    for (const v of m) {
      expect(rest[2 * v]).toBeGreaterThan(300);
      const r0 = Math.hypot(rest[2 * v] - px, rest[2 * v + 1] - py);
      const r1 = Math.hypot(posed[2 * v] - px, posed[2 * v + 1] - py);
      if (r0 > 135) {
        beyond++;
        expect(r1).toBeCloseTo(r0, 6);
      } else expect(r1).toBeLessThanOrEqual(r0 + 1e-9);
    }
    expect(beyond).toBeGreaterThan(3);
    // The paper's rigid mode keeps every moved vertex's distance.
    ed.setDeformMode('rigid');
    const rigid = ed.posed()!.vertices;
    for (const v of moved(rest, rigid)) {
      expect(Math.hypot(rigid[2 * v] - px, rigid[2 * v + 1] - py)).toBeCloseTo(Math.hypot(rest[2 * v] - px, rest[2 * v + 1] - py), 4);
    }
    ed.setDeformMode('smooth');
    // The tip joint went with it: now below-right of the pivot (clockwise on screen).
    const tip = ed.posed()!.joints;
    expect(tip[2 * part.tipJoint + 1]).toBeGreaterThan(py + 50);
  });

  it('a second rotation composes with the first and undo/redo walk them back and forth', () => {
    const rest = ed.posed()!;
    const drag = (from: { x: number; y: number }, to: { x: number; y: number }) => {
      ed.pointerMove(from);
      ed.pointerDown(from);
      ed.pointerMove(to);
      ed.pointerUp(to);
    };
    drag({ x: 420, y: 300 }, { x: 400, y: 400 });
    drag({ x: 300, y: 180 }, { x: 200, y: 200 });
    expect(ed.current.pose).toHaveLength(2);
    const both = ed.posed()!;
    ed.undo();
    expect(ed.current.pose).toHaveLength(1);
    const one = ed.posed()!;
    expect(moved(one.vertices, both.vertices).length).toBeGreaterThan(0);
    ed.undo();
    expect(moved(rest.vertices, ed.posed()!.vertices)).toEqual([]);
    ed.redo();
    ed.redo();
    expect(moved(both.vertices, ed.posed()!.vertices)).toEqual([]);
    ed.resetPose();
    expect(ed.current.pose).toHaveLength(0);
    ed.undo();
    expect(ed.current.pose).toHaveLength(2);
  });

  it('picks on the posed skeleton: after turning the right arm 45° down, a press where it now lies picks it', () => {
    ed.pointerMove({ x: 420, y: 300 });
    const arm = ed.hover!.bone;
    const pj = ed.posed()!.joints;
    const px = pj[2 * ed.hover!.pivotJoint], py = pj[2 * ed.hover!.pivotJoint + 1];
    ed.pointerDown({ x: 420, y: 300 });
    const a = Math.PI / 4, r = 120;
    ed.pointerMove({ x: px + r * Math.cos(a / 2), y: py + r * Math.sin(a / 2) });
    ed.pointerUp({ x: px + r * Math.cos(a), y: py + r * Math.sin(a) });
    expect((ed.current.pose[0] as RotateCommand).angle).toBeCloseTo(a - Math.atan2(300 - py, 420 - px), 9);
    // (px + 100 cos 45°, py + 100 sin 45°) is empty paper at rest, and the arm after the turn.
    const p = { x: px + 100 * Math.cos(a), y: py + 100 * Math.sin(a) };
    const rig = ed.current.rig!;
    expect(triangleAt(rig.mesh, rig.mesh.vertices, p.x, p.y)).toBe(-1);
    const part = ed.pickAt(p);
    expect(part?.bone).toBe(arm);
    expect(part?.triangles).toEqual((ed.current.pose[0] as RotateCommand).region);
  });

  it('Escape during a drag cancels it and commits nothing', () => {
    ed.pointerMove({ x: 420, y: 300 });
    ed.pointerDown({ x: 420, y: 300 });
    ed.pointerMove({ x: 400, y: 400 });
    ed.cancel();
    expect(ed.state.name).toBe('pose.hovering');
    expect(ed.preview).toBeNull();
    expect(ed.current.pose).toHaveLength(0);
  });

  it('a click without movement commits nothing', () => {
    ed.pointerMove({ x: 420, y: 300 });
    ed.pointerDown({ x: 420, y: 300 });
    ed.pointerUp({ x: 420, y: 300 });
    expect(ed.doc.done).toHaveLength(1);
  });

  it('a failing outline is reported and leaves the work untouched', async () => {
    const before = ed.current;
    ed.setTool('pen');
    ed.pointerDown({ x: 10, y: 10 });
    ed.pointerUp({ x: 10, y: 10 });
    await flush();
    expect(ed.lastError?.code).toBe('TOO_FEW_POINTS');
    expect(ed.current).toBe(before);
  });
});

describe('strokeFrame', () => {
  it('keeps an outline inside the frame as it is, and grows and shifts the frame for one that reaches past it', () => {
    const inside = Float64Array.from([100, 100, 200, 100, 150, 200]);
    expect(strokeFrame(inside, { width: 1024, height: 768 })).toEqual({ points: inside, width: 1024, height: 768 });
    const out = strokeFrame(Float64Array.from([-50, 10, 150, 10, 50, 300]), { width: 80, height: 110 });
    expect(Array.from(out.points)).toEqual([14.5, 14.5, 214.5, 14.5, 114.5, 304.5]); // pad = 5% of 290
    expect(out).toMatchObject({ width: 229, height: 319 });
  });
});

describe('detail re-runs', () => {
  it('ignore stale results: only the newest request lands', async () => {
    const base = strokePipeline();
    const resolvers: ((rig: RigData) => void)[] = [];
    const rigs: RigData[] = [];
    const slow: PipelineService = {
      rigForPicture: base.rigForPicture,
      async rigForStroke(p, w, h, d) {
        const rig = await base.rigForStroke(p, w, h, d);
        rigs.push(rig);
        return new Promise((resolve) => resolvers.push(() => resolve(rig)));
      },
    };
    const ed = new Editor(slow);
    const first = ed.openStroke(crossStroke());
    await flush();
    resolvers[0](rigs[0]);
    await first;
    const a = ed.setDetail(0.1);
    const b = ed.setDetail(0.9);
    await flush();
    expect(ed.busy).toBe(2);
    resolvers[2](rigs[2]); // newest first
    resolvers[1](rigs[1]); // then the stale one
    expect(await b).toBe(true);
    expect(await a).toBe(false);
    expect(ed.current.detail).toBe(0.9);
    expect(ed.current.rig).toBe(rigs[2]);
    expect(ed.busy).toBe(0);
    ed.undo();
    expect(ed.current.rig).toBe(rigs[0]);
  });
});
