import { toEditorError } from '../editor/PipelineService.ts';
import type { PictureInfo } from '../model/types.ts';
import { hasAnyKey } from '../model/keys.ts';
import { looksLikeProject, projectText, readProject } from '../project/projectFile.ts';
import { clearWork, saveWork } from '../project/autosave.ts';
import { download } from './ExportDialog.ts';
import type { App } from './App.ts';

const autosaveMs = 300;

/** PNG bytes of a picture for a project: the file itself when it is a PNG, else the bitmap re-encoded. */
export async function pngOf(source: Blob | undefined, bitmap: ImageBitmap | undefined): Promise<Uint8Array | null> {
  if (source) {
    const bytes = new Uint8Array(await source.arrayBuffer());
    if (bytes[0] === 0x89 && bytes[1] === 0x50 && bytes[2] === 0x4e && bytes[3] === 0x47) return bytes;
  }
  if (!bitmap) return null;
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  canvas.getContext('2d')!.drawImage(bitmap, 0, 0);
  return new Uint8Array(await (await canvas.convertToBlob({ type: 'image/png' })).arrayBuffer());
}

/** The document as project text, or null when there is nothing to save (no picture, or a drawn outline). */
export async function currentProjectText(app: App): Promise<string | null> {
  const ed = app.editor;
  const s = ed.current;
  if (!s.picture || !s.rig || s.picture.kind === 'stroke') return null;
  const png = await pngOf(app.sources.get(s.picture.id), app.bitmaps.get(s.picture.id));
  if (!png) return null;
  const d = ed.deformation();
  return projectText(s, png, ed.folded(), d && hasAnyKey(s.animation) ? ed.animationPose(d) : null, { settings: ed.pipelineSettings(), layers: ed.partLayers() });
}

/** "Save project": downloads `<name>.hone.json`. */
export async function saveProjectFile(app: App): Promise<void> {
  const text = await currentProjectText(app);
  const picture = app.editor.current.picture;
  if (!text || !picture) {
    app.editor.fail({ code: 'NOTHING_TO_SAVE', message: picture?.kind === 'stroke' ? 'A drawn outline cannot be saved as a project yet: open a picture.' : 'There is no picture to save yet.' });
    return;
  }
  const stem = picture.name.replace(/\.hone\.json$|\.[a-z0-9]+$/i, '').replace(/[^\w.-]+/g, '-') || 'character';
  download(`${stem}.hone.json`, 'application/json', text);
  app.editor.notice = `saved ${stem}.hone.json`;
  app.requestFrame();
}

/** Whether a dropped or chosen file is a project (named .json or starting with `{`). */
export async function isProjectFile(blob: Blob, name: string): Promise<boolean> {
  return looksLikeProject(name, new Uint8Array(await blob.slice(0, 64).arrayBuffer()));
}

/**
 * Opens project text: checks it (core's parseProject), then opens its picture with its settings, pose and
 * animation. A damaged or foreign file is told in the page and the current work stays as it is.
 */
export async function openProjectText(app: App, text: string, name: string, kind: PictureInfo['kind'] = 'file'): Promise<boolean> {
  app.errorWhat = `“${name}”`;
  let read;
  try {
    read = readProject(text);
  } catch (e) {
    app.editor.fail(toEditorError(e));
    return false;
  }
  const pictureName = name.replace(/\.hone\.json$|\.json$/i, '') || 'project';
  return app.openBlob(new Blob([read.png as BlobPart], { type: 'image/png' }), pictureName, kind, read.restore);
}

/** Autosaves the document to IndexedDB a moment after each change (only when it changed). */
export function installAutosave(app: App): void {
  let timer: ReturnType<typeof setTimeout> | undefined;
  let savedDoc = app.editor.doc;
  // Bring to front / Send back change the depth order outside the document: saved too.
  let savedLayers = app.editor.partLayers();
  app.editor.subscribe(() => {
    if ((app.editor.doc === savedDoc && app.editor.partLayers() === savedLayers) || !app.autosaveEnabled) return;
    clearTimeout(timer);
    timer = setTimeout(async () => {
      timer = undefined;
      const doc = app.editor.doc;
      const layers = app.editor.partLayers();
      try {
        const text = await currentProjectText(app);
        const picture = app.editor.current.picture;
        if (!text || !picture) return;
        await saveWork({ text, name: picture.name, kind: picture.kind === 'sample' ? 'sample' : 'file', savedAt: Date.now() });
        savedDoc = doc;
        savedLayers = layers;
        app.autosaves++;
      } catch (e) {
        app.editor.notice = `autosave failed: ${(e as Error).message ?? e}`;
      }
    }, autosaveMs);
  });
}

/** "New": forgets the autosave and opens the sample again. */
export async function newFromSample(app: App, openSample: () => Promise<void>): Promise<void> {
  await clearWork();
  await openSample();
}
