// Real consumers open what `hone export` writes: sharp (GIF), upng-js (APNG), gltf-validator (.glb) in node,
// PixiJS's Spritesheet and three.js's GLTFLoader + AnimationMixer in Chromium (one browser for both).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { readFileSync } from 'node:fs';
import { extname, join, resolve } from 'node:path';
import sharp from 'sharp';
import UPNG from 'upng-js';
import { chromium, type Browser } from 'playwright-core';
// @ts-expect-error gltf-validator ships no types
import { validateBytes } from 'gltf-validator';
import { hone, temporaryFolder } from '../cliHarness.ts';

const repo = resolve(import.meta.dirname, '../../../..');
const char1 = resolve(repo, '../shared/data/animated-drawings/characters/char1/texture.png');
const sprite = resolve(repo, '../shared/data/kenney/player_walk1.png');
let folder: string;
let server: Server;
let origin: string;
let browser: Browser;

const pages: Record<string, string> = {
  '/pixi.html': '<!doctype html><script src="/node_modules/pixi.js/dist/pixi.min.js"></script>',
  '/three.html': `<!doctype html><script type="importmap">{"imports": {"three": "/node_modules/three/build/three.module.js",
    "three/addons/": "/node_modules/three/examples/jsm/"}}</script>`,
};
const types: Record<string, string> = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json', '.png': 'image/png', '.glb': 'model/gltf-binary' };

beforeAll(async () => {
  folder = temporaryFolder();
  const runs = [
    ['export', sprite, '--format', 'spritesheet', '--motion', 'walk', '--fps', '8', '--size', '60x80', '-o', join(folder, 'walk.png')],
    ['export', char1, '--format', 'gltf', '--motion', 'wave', '--fps', '12', '-o', join(folder, 'wave.glb')],
    ['export', char1, '--format', 'gif', '--motion', 'wave', '--fps', '8', '--size', '160x200', '-o', join(folder, 'wave.gif')],
    ['export', sprite, '--format', 'apng', '--motion', 'jump', '--fps', '10', '--background', 'transparent', '-o', join(folder, 'jump.png')],
  ];
  for (const args of runs) {
    const result = await hone(...args);
    if (result.code !== 0) throw new Error(`${args.join(' ')}: ${result.stderr}`);
  }
  server = createServer(async (request, response) => {
    const url = new URL(request.url ?? '/', 'http://x');
    const path = url.pathname;
    try {
      if (pages[path]) return void response.writeHead(200, { 'content-type': 'text/html' }).end(pages[path]);
      const file = path.startsWith('/node_modules/') ? join(repo, path) : path.startsWith('/out/') ? join(folder, path.slice(5)) : '';
      if (!file || file.includes('..')) throw new Error('no');
      response.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(await readFile(file));
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  origin = `http://127.0.0.1:${(server.address() as { port: number }).port}`;
  browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await new Promise((r) => server?.close(r));
});

describe('exports opened by real consumers', () => {
  it('GIF: sharp decodes every frame, the waving arm moves between frames', async () => {
    const path = join(folder, 'wave.gif');
    const meta = await sharp(path, { animated: true }).metadata();
    expect(meta).toMatchObject({ pages: 16, width: 160, pageHeight: 200 });
    const { data } = await sharp(path, { animated: true }).raw().toBuffer({ resolveWithObject: true });
    const frameBytes = 160 * 200 * 4;
    let changed = 0;
    for (let i = 0; i < frameBytes; i += 4) if (Math.abs(data[i] - data[frameBytes * 2 + i]) > 60) changed++;
    expect(changed).toBeGreaterThan(100); // frame 0 vs frame 2: the hand has moved
  });

  it('APNG: upng-js decodes all frames with their partial alpha', () => {
    const decoded = UPNG.decode(new Uint8Array(readFileSync(join(folder, 'jump.png'))));
    expect(decoded.frames).toHaveLength(13); // a one-shot 1.2 s at 10 fps
    const alpha = new Set<number>();
    const first = new Uint8Array(UPNG.toRGBA8(decoded)[0]);
    for (let i = 3; i < first.length; i += 4) alpha.add(first[i]);
    expect([...alpha].filter((a) => a > 0 && a < 255).length).toBeGreaterThan(10);
  });

  it('.glb: gltf-validator reports 0 errors and 0 warnings', async () => {
    const report = await validateBytes(new Uint8Array(readFileSync(join(folder, 'wave.glb'))));
    expect(report.issues.messages.filter((m: { severity: number }) => m.severity <= 1)).toEqual([]);
    expect(report.info).toMatchObject({ animationCount: 1, hasTextures: true });
  });

  it("PixiJS's Spritesheet parses the atlas: 8 frames of 60×80 and the walk animation", async () => {
    const page = await browser.newPage();
    await page.goto(`${origin}/pixi.html`);
    const result = await page.evaluate(async () => {
      const PIXI = (window as unknown as { PIXI: any }).PIXI;
      const atlas = await (await fetch('/out/walk.json')).json();
      const texture = await PIXI.Assets.load('/out/walk.png');
      const sheet = new PIXI.Spritesheet(texture, atlas);
      await sheet.parse();
      const frames = Object.values(sheet.textures) as { frame: { width: number; height: number } }[];
      const sprite = new PIXI.AnimatedSprite(sheet.animations.walk);
      return { count: frames.length, sizes: [...new Set(frames.map((f) => `${f.frame.width}x${f.frame.height}`))], totalFrames: sprite.totalFrames };
    });
    await page.close();
    expect(result).toEqual({ count: 8, sizes: ['60x80'], totalFrames: 8 });
  });

  it("three.js's GLTFLoader loads a SkinnedMesh and an AnimationMixer turns its bones", async () => {
    const page = await browser.newPage();
    await page.goto(`${origin}/three.html`);
    // A string, not a function: vitest would rewrite a function's import() for node.
    const result = await page.evaluate(`(async () => {
      const THREE = await import('three');
      const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
      const gltf = await new GLTFLoader().loadAsync('/out/wave.glb');
      let skinned = null;
      gltf.scene.traverse((o) => { if (o.isSkinnedMesh) skinned = o; });
      const clip = gltf.animations[0];
      const mixer = new THREE.AnimationMixer(gltf.scene);
      mixer.clipAction(clip).play();
      mixer.update(0);
      const names = new Set(clip.tracks.map((t) => t.name.split('.')[0]));
      const bones = skinned.skeleton.bones.filter((b) => names.has(b.name));
      const before = bones.map((b) => b.quaternion.clone());
      mixer.update(clip.duration / 8);
      const turned = Math.max(...bones.map((b, i) => b.quaternion.angleTo(before[i])));
      return { skinned: !!skinned, joints: skinned.skeleton.bones.length, animated: bones.length, duration: clip.duration, turned, textured: !!skinned.material.map };
    })()`) as { skinned: boolean; joints: number; animated: number; duration: number; turned: number; textured: boolean };
    await page.close();
    expect(result.skinned).toBe(true);
    expect(result.textured).toBe(true);
    expect(result.animated).toBeGreaterThan(1);
    expect(result.duration).toBeCloseTo(2, 5);
    expect(result.turned).toBeGreaterThan(0.1); // radians
  });
});
