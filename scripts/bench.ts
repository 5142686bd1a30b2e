// `npm run bench`: Hone's pipeline on 1024×1024 silhouettes and on the shared pictures, with
// scikit-image's `skeletonize` timed on the same 1024×1024 mask in the same run as a baseline.
// Prints one JSON object.
import { spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import sharp from 'sharp';
import { main } from '../packages/cli/src/main.ts';

const root = resolve(import.meta.dirname, '..');
const data = resolve(root, '../shared/data');
const folder = join(tmpdir(), 'hone-bench');
mkdirSync(folder, { recursive: true });

// A 1024×1024 silhouette: char1's hand-made mask scaled to 960 px high, centred, black on white and as alpha.
const size = 1024;
const mask = await sharp(resolve(data, 'animated-drawings/characters/char1/mask.png'))
  .greyscale()
  .resize({ height: 960, kernel: 'nearest' })
  .threshold(128)
  .raw()
  .toBuffer({ resolveWithObject: true });
const silhouette = new Uint8Array(size * size);
const left = (size - mask.info.width) >> 1;
const top = (size - mask.info.height) >> 1;
for (let y = 0; y < mask.info.height; y++) {
  for (let x = 0; x < mask.info.width; x++) silhouette[(y + top) * size + x + left] = mask.data[(y * mask.info.width + x) * mask.info.channels] > 127 ? 1 : 0;
}
const blackOnWhite = Buffer.alloc(size * size * 4);
const alpha = Buffer.alloc(size * size * 4);
for (let i = 0; i < size * size; i++) {
  const ink = silhouette[i] === 1;
  blackOnWhite.fill(ink ? 0 : 255, 4 * i, 4 * i + 3);
  blackOnWhite[4 * i + 3] = 255;
  alpha.fill(40, 4 * i, 4 * i + 3);
  alpha[4 * i + 3] = ink ? 255 : 0;
}
const raw = { raw: { width: size, height: size, channels: 4 as const } };
const files = {
  silhouette: join(folder, 'silhouette-1024.png'),
  silhouetteAlpha: join(folder, 'silhouette-1024-alpha.png'),
  maskRaw: join(folder, 'silhouette-1024.u8'),
};
writeFileSync(files.silhouette, await sharp(blackOnWhite, raw).png().toBuffer());
writeFileSync(files.silhouetteAlpha, await sharp(alpha, raw).png().toBuffer());
writeFileSync(files.maskRaw, silhouette);

const inputs = [
  files.silhouette,
  files.silhouetteAlpha,
  ...['char1', 'char2', 'char3', 'char4'].map((c) => resolve(data, 'animated-drawings/characters', c, 'texture.png')),
  resolve(data, 'kenney/bunny1_stand.png'),
];
let output = '';
const code = await main(['bench', ...inputs, '--runs', '50'], { stdout: (t) => void (output += t), stderr: (t) => void process.stderr.write(t) });
if (code !== 0) process.exit(code);
const hone = JSON.parse(output);

// The baseline: scikit-image's skeletonize alone on the same 1024×1024 mask, median of 20 runs.
const python = `
import sys, time, json, numpy as np
from skimage.morphology import skeletonize
m = np.fromfile(sys.argv[1], dtype=np.uint8).reshape(${size}, ${size}).astype(bool)
skeletonize(m)
t = []
for _ in range(20):
    s = time.perf_counter(); skeletonize(m); t.append((time.perf_counter() - s) * 1000)
t.sort()
print(json.dumps({"skeletonizeMs": round((t[9] + t[10]) / 2, 3)}))
`;
const skimage = spawnSync('python3', ['-c', python, files.maskRaw], { encoding: 'utf8' });
const baseline = skimage.status === 0 ? JSON.parse(skimage.stdout) : { skipped: 'python3 with scikit-image not found (pip install scikit-image)' };
const silhouetteTotal = hone.results[0].medianMs.total;
console.log(
  JSON.stringify(
    {
      ...hone,
      baseline: { library: 'scikit-image skeletonize, same 1024×1024 mask', ...baseline },
      ratio: baseline.skeletonizeMs ? { honeMaskToSkeletonOverSkeletonize: Math.round((silhouetteTotal / baseline.skeletonizeMs) * 1000) / 1000 } : undefined,
    },
    null,
    2,
  ),
);
