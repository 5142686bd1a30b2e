import type { Editor } from '../editor/Editor.ts';
import { toEditorError } from '../editor/PipelineService.ts';
import { startExport, type ExportJob } from '../worker/ExportJob.ts';
import type { ExportFile, ExportFormat } from '../worker/exportProtocol.ts';
import { analysisSide } from '../worker/WorkerPipeline.ts';
import { hasAnyKey } from '../model/keys.ts';
import { $ } from './chrome.ts';

/** Saves bytes as a download named `name`. */
export function download(name: string, type: string, bytes: Uint8Array | string): void {
  const url = URL.createObjectURL(new Blob([bytes as BlobPart], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/**
 * The export dialog: format, size, background; the timeline's fps and length. The export runs in its own
 * worker with a progress bar and a Cancel button; the result downloads (a PNG sequence is offered as links).
 */
export class ExportDialog {
  job: ExportJob | null = null;
  /** The last finished export's files (for the tests), newest export only. */
  lastFiles: readonly ExportFile[] = [];
  lastMs = 0;
  /** 'idle' | 'running' | 'done' | 'cancelled' | 'failed'. */
  status = 'idle';
  progress = { done: 0, total: 0 };

  constructor(private readonly editor: Editor, private readonly bitmapOf: (id: number) => ImageBitmap | undefined) {
    $('export-close').addEventListener('click', () => this.close());
    $('export-cancel').addEventListener('click', () => this.cancel());
    $('export-go').addEventListener('click', () => void this.run());
    $('export-format').addEventListener('change', () => this.refresh());
  }

  get open(): boolean {
    return !$('export-dialog').hidden;
  }

  show(): void {
    $('export-dialog').hidden = false;
    this.refresh();
  }

  close(): void {
    this.cancel();
    $('export-dialog').hidden = true;
  }

  /** Stops a running export (nothing downloads). */
  cancel(): void {
    if (!this.job) return;
    this.job.cancel();
    this.job = null;
    this.status = 'cancelled';
    this.editor.notice = 'export cancelled: nothing was saved';
    this.setRunning(false);
    $('export-stage').textContent = 'Cancelled';
    this.editor.selectKey(this.editor.selectedKey);
  }

  refresh(): void {
    const a = this.editor.current.animation;
    const gltf = $<HTMLSelectElement>('export-format').value === 'gltf';
    for (const id of ['export-width', 'export-height', 'export-transparent', 'export-colour']) $<HTMLInputElement>(id).disabled = gltf;
    $('export-timing').textContent = hasAnyKey(a)
      ? `${Math.round(a.duration * a.fps)} frames: ${a.fps} fps × ${a.duration} s${a.loop ? ', looping' : ''} (from the timeline)`
      : 'No animation yet: set keys or pick a motion preset first.';
    $<HTMLButtonElement>('export-go').disabled = !hasAnyKey(a) || this.job !== null || this.editor.current.picture?.kind === 'stroke';
    if (this.editor.current.picture?.kind === 'stroke') $('export-timing').textContent = 'A drawn outline has no picture to export yet: open a picture.';
  }

  private setRunning(running: boolean): void {
    $('export-cancel').hidden = !running;
    $<HTMLButtonElement>('export-go').disabled = running;
    $('export-progress').hidden = !running && this.status !== 'cancelled';
    this.refresh();
  }

  /** Starts the export of the document's animation; resolves when it ends (done, cancelled or failed). */
  async run(): Promise<void> {
    const s = this.editor.current;
    const a = s.animation;
    const bitmap = s.picture ? this.bitmapOf(s.picture.id) : undefined;
    if (!s.rig || !s.picture || !bitmap || !hasAnyKey(a) || this.job) return;
    const format = $<HTMLSelectElement>('export-format').value as ExportFormat;
    const width = Math.round(Number($<HTMLInputElement>('export-width').value));
    const height = Math.round(Number($<HTMLInputElement>('export-height').value));
    const colour = $<HTMLInputElement>('export-colour').value;
    const background = $<HTMLInputElement>('export-transparent').checked
      ? ('transparent' as const)
      : ([1, 3, 5].map((i) => parseInt(colour.slice(i, i + 2), 16)) as [number, number, number]);
    // The worker rebuilds the rig the editor shows: same analysis copy, same detail, same root.
    const k = Math.min(1, analysisSide / Math.max(bitmap.width, bitmap.height));
    const copy = await createImageBitmap(bitmap, { resizeWidth: Math.max(1, Math.round(bitmap.width * k)), resizeHeight: Math.max(1, Math.round(bitmap.height * k)), resizeQuality: 'high' });
    // The frames are drawn from the full-size picture (the rig is scaled up to it in the worker).
    const full = k < 1 ? await createImageBitmap(bitmap) : undefined;
    const size = width >= 8 && height >= 8 ? { width: Math.min(4096, width), height: Math.min(4096, height) } : undefined;
    const name = (a.name || 'animation').replace(/[^\w.-]+/g, '-');
    this.status = 'running';
    this.progress = { done: 0, total: 0 };
    $('export-links').replaceChildren();
    $('export-bar').style.width = '0%';
    $('export-stage').textContent = 'Starting…';
    const job = startExport(
      { format, bitmap: copy, full, fullWidth: s.picture.width, fullHeight: s.picture.height, detail: s.detail, root: s.rootJoint, limits: s.limits, deformation: this.editor.deformMode, animation: a, size, background, name },
      (done, total, stage) => {
        this.progress = { done, total };
        $('export-bar').style.width = `${Math.round((100 * done) / Math.max(1, total))}%`;
        $('export-stage').textContent = total > 1 ? `${stage} ${done}/${total}` : stage;
      },
    );
    this.job = job;
    this.setRunning(true);
    try {
      const result = await job.result;
      if (this.job !== job || !result) return;
      this.job = null;
      this.status = 'done';
      this.lastFiles = result.files;
      this.lastMs = result.ms;
      this.deliver(format, result.files);
      this.editor.notice = `exported ${result.files.length} file(s) in ${(result.ms / 1000).toFixed(1)} s${result.note ? ` (${result.note})` : ''}`;
      $('export-stage').textContent = `Done in ${(result.ms / 1000).toFixed(1)} s`;
    } catch (e) {
      if (this.job !== job) return;
      this.job = null;
      this.status = 'failed';
      this.editor.fail(toEditorError(e));
    } finally {
      if (this.job === null) this.setRunning(false);
      this.editor.selectKey(this.editor.selectedKey);
    }
  }

  /** Downloads the files; a PNG sequence is offered as one link per frame (browsers block dozens of downloads). */
  private deliver(format: ExportFormat, files: readonly ExportFile[]): void {
    if (format !== 'png-sequence') {
      for (const f of files) download(f.name, f.type, f.bytes);
      return;
    }
    const links = files.map((f) => {
      const a = document.createElement('a');
      a.href = URL.createObjectURL(new Blob([f.bytes as BlobPart], { type: f.type }));
      a.download = f.name;
      a.textContent = f.name;
      return a;
    });
    $('export-links').replaceChildren(...links);
  }
}
