// Shared set-up for the end-to-end tests and the bench: a Vite server on a free port and Debian's Chromium.
import { createServer, type ViteDevServer } from 'vite';
import { chromium, type Browser, type Page } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { createServer as netServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';

export const webDir = fileURLToPath(new URL('..', import.meta.url));
export const dataDir = fileURLToPath(new URL('../../../../shared/data/', import.meta.url));
/** Where the end-to-end tests write the screenshots the docs show. */
export const screenshotsDir = resolve(webDir, '../../docs/screenshots');

/** A free TCP port on 127.0.0.1. */
export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = netServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const port = (s.address() as { port: number }).port;
      s.close(() => resolve(port));
    });
  });
}

/** Starts the editor's dev server; returns it and its address. */
export async function startServer(): Promise<{ server: ViteDevServer; url: string }> {
  const port = await freePort();
  const server = await createServer({
    configFile: `${webDir}/vite.config.ts`,
    server: { port, host: '127.0.0.1', strictPort: true, hmr: false },
    logLevel: 'error',
  });
  await server.listen();
  return { server, url: `http://127.0.0.1:${port}/` };
}

/** Debian's Chromium, headless; WebGL through SwiftShader since there is no GPU. */
export async function launchBrowser(): Promise<Browser> {
  const executablePath = process.env.CHROMIUM ?? execFileSync('which', ['chromium']).toString().trim();
  return chromium.launch({
    executablePath,
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    ],
  });
}

/** Opens the editor and collects console errors and page errors into `errors`. */
export async function openEditor(browser: Browser, url: string, errors: string[], size = { width: 1280, height: 860 }): Promise<Page> {
  const page = await browser.newPage({ viewport: size, deviceScaleFactor: 1 });
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  return page;
}

/** Waits until the editor has a rig and nothing is in flight. */
export async function waitReady(page: Page, timeout = 30_000): Promise<void> {
  await page.waitForFunction(() => {
    const h = (window as unknown as { __hone?: { ready: boolean; busy: boolean } }).__hone;
    return h && h.ready && !h.busy;
  }, undefined, { timeout });
}

/**
 * One end-to-end file's editor: `start` makes the screenshot folder, starts the dev server and the browser,
 * opens the editor (console errors into `errors`) and waits for its rig; `stop` closes whatever was started.
 */
export function editorSession(errors: string[]): { start(): Promise<Page>; stop(): Promise<void> } {
  let server: ViteDevServer | undefined;
  let browser: Browser | undefined;
  return {
    async start() {
      mkdirSync(screenshotsDir, { recursive: true });
      ({ server } = await startServer());
      browser = await launchBrowser();
      const page = await openEditor(browser, server.resolvedUrls!.local[0], errors);
      await waitReady(page, 60_000);
      return page;
    },
    async stop() {
      await browser?.close();
      await server?.close();
    },
  };
}
