/**
 * The page's controls for cuts, made here so that the fixed markup (index.html) stays as it is: the Cut tool's
 * toolbar button, an "Inner lines" checkbox under Detail (a drawing's inner lines used as cuts, on by default),
 * and "Bring to front" / "Send back" for the part last picked.
 */
import type { App } from '../../ui/App.ts';
import { addToolButton, pipelineCheckbox } from '../chromeControls.ts';

/** Adds the controls to the page and binds them. */
export function installCutChrome(app: App): void {
  addToolButton(app, 'tool-cut', 'Cut <kbd>C</kbd>', 'Cut: draw along the line where a part lies over the body (an arm across the chest); it becomes a limb of its own (C)');
  const detail = document.getElementById('detail');
  if (detail && !document.getElementById('inner-lines')) {
    const label = pipelineCheckbox(app, 'inner-lines', 'Inner lines (a drawing\'s lines inside its outline cut out parts)', 'innerLines', true);
    const depth = document.createElement('p');
    depth.className = 'note';
    depth.innerHTML = '<button id="part-front" title="Draw the part last picked in front of the others (])">Bring to front</button> '
      + '<button id="part-back" title="Draw the part last picked behind the others">Send back</button>';
    detail.after(label, depth);
    depth.querySelector('#part-front')!.addEventListener('click', () => app.run('part-front'));
    depth.querySelector('#part-back')!.addEventListener('click', () => app.run('part-back'));
  }
}

/** Brings the Cut button, the Inner lines box and the depth buttons in line with the editor. */
export function updateCutChrome(app: App): void {
  const ed = app.editor;
  document.getElementById('tool-cut')?.setAttribute('aria-pressed', String(ed.tool === 'cut'));
  const box = document.getElementById('inner-lines') as HTMLInputElement | null;
  if (box) box.checked = app.pipeline.innerLines;
  const front = document.getElementById('part-front') as HTMLButtonElement | null;
  const back = document.getElementById('part-back') as HTMLButtonElement | null;
  const none = !ed.lastPicked || !ed.current.rig;
  if (front) front.disabled = none;
  if (back) back.disabled = none;
}
