/**
 * The page's controls for the Skeleton tool and the Holes setting, made here so that the fixed markup
 * (index.html) stays as it is: the toolbar button, a Holes checkbox under Detail, a line saying how many
 * skeleton edits apply, and the right click that removes a joint.
 */
import type { App } from '../../ui/App.ts';
import { addToolButton, pipelineCheckbox } from '../chromeControls.ts';
import { toImage } from '../../render/view.ts';
import { removeJointAt } from './skeletonActions.ts';
import { skeletonEditsOf, skippedEditsOf } from './editedRig.ts';

/** Adds the controls to the page and binds them. */
export function installSkeletonChrome(app: App): void {
  addToolButton(app, 'tool-skeleton', 'Skeleton <kbd>B</kbd>', 'Skeleton: drag a joint to move it, double-click a bone to add one, Delete or right-click a joint to remove it (B)');
  const detail = document.getElementById('detail');
  if (detail && !document.getElementById('holes')) {
    const label = pipelineCheckbox(app, 'holes', 'Holes (keep the gaps inside the character)', 'holes', true);
    const edits = document.createElement('p');
    edits.id = 'skeleton-edits';
    edits.className = 'note';
    detail.after(label, edits);
  }
  const canvas = app.overlay.canvas;
  canvas.addEventListener('contextmenu', (e) => {
    if (app.editor.tool !== 'skeleton') return;
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    const p = toImage(app.view, e.clientX - r.left, e.clientY - r.top);
    app.editor.skeletonAction((ctx) => removeJointAt(ctx, p));
  });
}

/** Brings the Skeleton button, the Holes box and the edits line in line with the editor. */
export function updateSkeletonChrome(app: App): void {
  const ed = app.editor;
  document.getElementById('tool-skeleton')?.setAttribute('aria-pressed', String(ed.tool === 'skeleton'));
  const box = document.getElementById('holes') as HTMLInputElement | null;
  if (box) box.checked = app.pipeline.holes;
  const line = document.getElementById('skeleton-edits');
  if (!line) return;
  const edits = skeletonEditsOf(ed.current.rig).length;
  const skipped = skippedEditsOf(ed.current.rig).length;
  const text = edits === 0 ? '' : `Skeleton: ${edits} edit(s), ${edits - skipped} applied${skipped ? `, ${skipped} skipped at this detail` : ''}`;
  if (line.textContent !== text) line.textContent = text;
}
