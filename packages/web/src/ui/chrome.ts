import { JointKind } from '../../../core/src/types.ts';
import type { PictureInfo, RigData } from '../model/types.ts';
import type { App } from './App.ts';
import { updateSkeletonChrome } from '../tools/skeleton/skeletonChrome.ts';
import { updateCutChrome } from '../tools/cut/cutChrome.ts';
import { updatePiecesChrome } from '../tools/pieces/piecesChrome.ts';

/** The element with this id (the page's markup is fixed in index.html). */
export function $<T extends HTMLElement = HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`#${id} is missing from the page`);
  return el as T;
}

/** Counts of what the pipeline found. */
export function rigCounts(rig: RigData) {
  const kinds = rig.skeleton.jointKinds;
  const count = (k: number) => kinds.reduce((n, x) => n + (x === k ? 1 : 0), 0);
  return {
    width: rig.width,
    height: rig.height,
    source: rig.source,
    contourPoints: rig.polygon.points.length / 2,
    vertices: rig.mesh.vertices.length / 2,
    triangles: rig.mesh.triangles.length / 3,
    joints: kinds.length,
    bones: rig.skeleton.bones.length / 2,
    ends: count(JointKind.end),
    branches: count(JointKind.branch),
    bends: count(JointKind.bend),
    analysisScale: rig.analysisScale,
  };
}

export function summaryOf(rig: RigData | null, picture: PictureInfo | null): string {
  if (!rig || !picture) return 'No picture';
  const c = rigCounts(rig);
  const analysed = c.analysisScale < 1 ? `, analysed at ${Math.round(c.width * c.analysisScale)}×${Math.round(c.height * c.analysisScale)}` : '';
  return `${picture.name} · ${c.width}×${c.height}${analysed} · ${c.joints} joints, ${c.bones} bones · ${c.triangles} triangles`;
}

const hints: Record<string, string> = {
  'pose.idle': 'Pose: hover a part to see what moves, then drag to turn it.',
  'pose.hovering': 'Drag to turn the highlighted part about its pivot (the red cross).',
  'pose.rotating': 'Turning… release to keep the pose, Esc to cancel.',
  'pen.idle': 'Pen: draw a closed outline; its skeleton appears when you let go.',
  'pen.drawing': 'Drawing… let go to close the outline.',
  'ik.idle': 'IK: drag the end of a limb (a hand, a foot); the chain back to the nearest branch point follows. Click a joint to select it.',
  'ik.dragging': 'Following… release to keep the pose, Esc to cancel.',
  'arap.idle': 'ARAP: click to place or remove a pin; drag any point, the pins hold.',
  'arap.dragging': 'Pulling… release to keep the shape, Esc to cancel.',
  'skeleton.idle': 'Skeleton: drag a joint; double-click a bone to add one; Delete or right-click removes; G: root.',
  'skeleton.dragging': 'Moving the joint… release to keep it, Esc to cancel.',
  'cut.idle': 'Cut: draw along the line where a part lies over the body (an arm across the chest); it becomes a limb of its own.',
  'cut.drawing': 'Cutting… let go to slit the mesh along the stroke.',
};

/** Brings toolbar, panel and status line in line with the editor. */
export function updateChrome(app: App): void {
  const ed = app.editor;
  const state = ed.state.name;
  $('tool-pose').setAttribute('aria-pressed', String(ed.tool === 'pose'));
  $('tool-pen').setAttribute('aria-pressed', String(ed.tool === 'pen'));
  $('tool-ik').setAttribute('aria-pressed', String(ed.tool === 'ik'));
  $('tool-arap').setAttribute('aria-pressed', String(ed.tool === 'arap'));
  $<HTMLSelectElement>('deform').value = ed.deformMode;
  updateSkeletonChrome(app);
  updateCutChrome(app);
  updatePiecesChrome(app);
  updateJointPanel(app);
  $<HTMLButtonElement>('undo').disabled = ed.doc.done.length === 0;
  $<HTMLButtonElement>('redo').disabled = ed.doc.undone.length === 0;
  $<HTMLButtonElement>('reset').disabled = ed.current.pose.length === 0;
  $('busy').hidden = ed.busy === 0;
  const overlay = app.overlay.canvas;
  overlay.className = ed.tool === 'pen' || ed.tool === 'arap' || ed.tool === 'cut' ? 'pen'
    : /\.(rotating|dragging)$/.test(state) ? 'rotating'
    : state === 'pose.hovering' || (ed.tool === 'ik' && ed.hoverJoint !== null) ? 'hovering' : '';
  for (const [layer, on] of Object.entries(app.layers)) $<HTMLInputElement>(`layer-${layer}`).checked = on;
  if (!app.detailPending && ed.busy === 0) {
    $<HTMLInputElement>('detail').value = String(ed.current.detail);
    $('detail-value').textContent = `${Math.round(ed.current.detail * 100)}%`;
  }
  const error = app.errorText();
  $('error').hidden = !error;
  $('error-text').textContent = error;
  const hint = hints[state] ?? '';
  $('status-hint').textContent = ed.notice ? `${ed.notice} — ${hint}` : hint;
  $('status-info').textContent = app.summary();
  const rig = ed.current.rig;
  const dl = $('summary');
  const rows = rig
    ? Object.entries(rigCounts(rig)).filter(([k]) => ['source', 'joints', 'ends', 'branches', 'bends', 'bones', 'triangles', 'contourPoints'].includes(k))
    : [];
  const html = rows.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join('') + `<dt>pose</dt><dd>${ed.current.pose.length} edit(s)</dd>`;
  if (lastSummary !== html) dl.innerHTML = lastSummary = html;
}

let lastSummary = '';
let lastJoint = '';

const degrees = (r: number) => (Number.isNaN(r) ? '' : String(Math.round((r * 180) / Math.PI)));

/** The side panel's joint section: the selected joint, set root, its bone's limits. */
function updateJointPanel(app: App): void {
  const ed = app.editor;
  const j = ed.selectedJoint;
  const d = ed.deformation();
  const rig = ed.current.rig;
  const valid = j !== null && rig !== null && j < rig.skeleton.jointKinds.length;
  const limit = valid ? ed.jointLimit(j) : null;
  const key = `${valid ? j : -1}|${d?.hierarchy.root}|${limit?.join(',')}`;
  if (key === lastJoint) return;
  lastJoint = key;
  const kind = valid ? ['end', 'branch', 'bend'][rig.skeleton.jointKinds[j]] ?? 'joint' : '';
  $('joint-name').textContent = valid ? `#${j} (${kind})${d?.hierarchy.root === j ? ', the root' : ''}` : 'none — click a joint';
  $<HTMLButtonElement>('set-root').disabled = !valid || d?.hierarchy.root === j;
  $<HTMLButtonElement>('default-root').disabled = ed.current.rootJoint === undefined;
  for (const id of ['limit-min', 'limit-max', 'limit-clear']) $<HTMLInputElement>(id).disabled = !limit;
  $<HTMLInputElement>('limit-min').value = limit ? degrees(limit[0]) : '';
  $<HTMLInputElement>('limit-max').value = limit ? degrees(limit[1]) : '';
}
