import './style.css';
import { App } from './ui/App.ts';
import { installHooks } from './ui/hooks.ts';
import { loadWork } from './project/autosave.ts';
import { openProjectText } from './ui/projectActions.ts';

/** The bundled sample: a drawing from Meta's Animated Drawings (MIT, licence beside it). */
const sampleUrl = `${import.meta.env.BASE_URL}samples/char1.png`;

async function start(): Promise<void> {
  const app = new App();
  installHooks(app);
  app.openSample = async () => {
    const response = await fetch(sampleUrl);
    if (!response.ok) {
      app.editor.fail({ code: 'NO_SAMPLE', message: `the sample ${sampleUrl} is missing (${response.status})` });
      return;
    }
    await app.openBlob(await response.blob(), 'sample (char1)', 'sample');
  };
  // Work autosaved before a reload or a crash comes back instead of the sample.
  const saved = await loadWork().catch(() => null);
  const restored = saved ? await openProjectText(app, saved.text, saved.name, saved.kind ?? 'file') : false;
  if (restored) app.editor.notice = `restored your work from ${new Date(saved!.savedAt).toLocaleTimeString()} (New starts again from the sample)`;
  else await app.openSample();
  app.autosaveEnabled = true;
}

start().catch((e) => {
  const el = document.getElementById('error-text');
  if (el) {
    el.textContent = `Hone could not start: ${e?.message ?? e}`;
    el.parentElement!.hidden = false;
  }
});
