import './style.css';
import { App } from './ui/App.ts';
import { installHooks } from './ui/hooks.ts';

/** The bundled sample: a drawing from Meta's Animated Drawings (MIT, licence beside it). */
const sampleUrl = `${import.meta.env.BASE_URL}samples/char1.png`;

async function start(): Promise<void> {
  const app = new App();
  installHooks(app);
  const response = await fetch(sampleUrl);
  if (!response.ok) {
    app.editor.fail({ code: 'NO_SAMPLE', message: `the sample ${sampleUrl} is missing (${response.status})` });
    return;
  }
  await app.openBlob(await response.blob(), 'sample (char1)', 'sample');
}

start().catch((e) => {
  const el = document.getElementById('error-text');
  if (el) {
    el.textContent = `Hone could not start: ${e?.message ?? e}`;
    el.parentElement!.hidden = false;
  }
});
