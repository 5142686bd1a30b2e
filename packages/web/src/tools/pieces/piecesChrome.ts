/**
 * The page's controls for several pieces, made here so that the fixed markup (index.html) stays as it is: a
 * Pieces checkbox beside Holes (every separate piece rigged, each with its own skeleton), the speck setting (pieces
 * under that share of the largest are dropped) and "Attach to bone" for the piece last picked.
 */
import type { App } from '../../ui/App.ts';
import { pipelineCheckbox } from '../chromeControls.ts';
import { armAttach } from './pieceActions.ts';
import { pieceCount } from '../../model/pieces.ts';

/** Adds the controls to the page (after the Holes box, else after Detail) and binds them. */
export function installPiecesChrome(app: App): void {
  if (document.getElementById('pieces')) return;
  const after = document.getElementById('holes')?.closest('label') ?? document.getElementById('detail');
  if (!after) return;
  const label = pipelineCheckbox(app, 'pieces', 'Pieces (rig every separate piece: a hat, a sword)', 'pieces', false);
  const specks = document.createElement('label');
  specks.innerHTML = 'Specks under <input type="number" id="speck-area" min="0" max="50" step="0.5" value="2" style="width:4em" /> % of the largest piece are dropped';
  const attach = document.createElement('p');
  attach.className = 'note';
  attach.innerHTML = '<button id="attach-piece" title="Hang the piece last picked on a bone of another piece: press, then click the bone">Attach to bone</button> <span id="pieces-note"></span>';
  after.after(label, specks, attach);
  const area = specks.querySelector('input')!;
  area.addEventListener('change', () => {
    const percent = Number(area.value);
    if (!(percent >= 0 && percent <= 50)) return;
    app.pipeline.minPieceArea = percent / 100;
    if (app.pipeline.pieces) app.setDetail(app.editor.current.detail);
  });
  attach.querySelector('button')!.addEventListener('click', () => {
    armAttach(app.editor);
    app.requestFrame();
  });
}

/** Brings the Pieces box, the speck setting and the Attach button in line with the editor. */
export function updatePiecesChrome(app: App): void {
  const box = document.getElementById('pieces') as HTMLInputElement | null;
  if (box) box.checked = app.pipeline.pieces;
  const rig = app.editor.current.rig;
  const button = document.getElementById('attach-piece') as HTMLButtonElement | null;
  if (button) {
    button.disabled = pieceCount(rig) < 2;
    button.setAttribute('aria-pressed', String(app.editor.attachFrom !== null));
  }
  const note = document.getElementById('pieces-note');
  if (!note) return;
  const count = pieceCount(rig);
  const links = rig?.pieces?.links.length ?? 0;
  const text = count > 1 ? `${count} pieces, ${links} attached` : '';
  if (note.textContent !== text) note.textContent = text;
}
