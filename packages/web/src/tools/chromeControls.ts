/**
 * Controls the tools add to the page beside the fixed markup (index.html): a toolbar button after the Pen's, and
 * a checkbox for a pipeline setting that re-runs the pipeline at the current detail when it changes.
 */
import type { App } from '../ui/App.ts';
import type { Action } from '../ui/shortcuts.ts';

/** The pipeline's on/off settings a checkbox can drive. */
export type PipelineSwitch = 'holes' | 'innerLines' | 'pieces';

/**
 * Adds toolbar button `id` (running action `id`) after the Pen's button, once.
 * @param html The button's text, with its key as `<kbd>`.
 */
export function addToolButton(app: App, id: Action & `tool-${string}`, html: string, title: string): void {
  const pen = document.getElementById('tool-pen');
  if (!pen || document.getElementById(id)) return;
  const button = document.createElement('button');
  button.id = id;
  button.className = 'tool';
  button.setAttribute('aria-pressed', 'false');
  button.title = title;
  button.innerHTML = html;
  button.addEventListener('click', () => app.run(id));
  pen.after(button);
}

/**
 * A label holding checkbox `id` bound to pipeline setting `setting`: a change sets it and rebuilds the rig at the
 * current detail. The caller puts the label on the page.
 * @param text The label's text after the box.
 */
export function pipelineCheckbox(app: App, id: string, text: string, setting: PipelineSwitch, checked: boolean): HTMLLabelElement {
  const label = document.createElement('label');
  label.innerHTML = `<input type="checkbox" id="${id}"${checked ? ' checked' : ''} /> ${text}`;
  const box = label.querySelector('input')!;
  box.addEventListener('change', () => {
    app.pipeline[setting] = box.checked;
    app.setDetail(app.editor.current.detail);
  });
  return label;
}
