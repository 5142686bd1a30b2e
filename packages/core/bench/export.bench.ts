// Bench: exporting 60 frames at 512×512 as an animated GIF (target ≤ 2 s). Prints JSON.
// Run: npx tsx packages/core/bench/export.bench.ts
import sharp from 'sharp';
import { resolve } from 'node:path';
import { buildRig } from '../src/pipeline/buildRig.ts';
import { buildBoneHierarchy } from '../src/hierarchy/buildBoneHierarchy.ts';
import { createMotion } from '../src/animate/createMotion.ts';
import { chooseDeformation } from '../src/export/chooseDeformation.ts';
import { cutoutTexture } from '../src/export/cutoutTexture.ts';
import { fitLayout } from '../src/export/fitLayout.ts';
import { renderFrame } from '../src/export/renderFrame.ts';
import { encodeGif } from '../src/export/encodeGif.ts';

const path = resolve(import.meta.dirname, '../../../../shared/data/animated-drawings/characters/char1/texture.png');
const { data, info } = await sharp(path).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
const picture = { width: info.width, height: info.height, data: new Uint8Array(data.buffer, data.byteOffset, data.length) };

const runs = 3;
const results: Record<string, number>[] = [];
let deformation = '';
for (let run = 0; run < runs; run++) {
  const t0 = performance.now();
  const rig = buildRig(picture);
  const { animation } = createMotion('wave', rig.skeleton, buildBoneHierarchy(rig.skeleton), { fps: 24, duration: 2.5 });
  const chosen = chooseDeformation(rig, animation);
  const t1 = performance.now();
  const texture = cutoutTexture(picture, rig.mask!);
  const layout = fitLayout(chosen.frames.bounds, { width: 512, height: 512 });
  const frames = chosen.frames.vertices.map((v, i) =>
    renderFrame(texture, chosen.puppet.mesh.vertices, v, chosen.puppet.mesh.triangles, layout, { background: [255, 255, 255] }, chosen.frames.references[i]),
  );
  const t2 = performance.now();
  const gif = encodeGif(frames, { fps: animation.fps });
  const t3 = performance.now();
  results.push({ frames: frames.length, rigAndPoseMs: t1 - t0, renderMs: t2 - t1, gifMs: t3 - t2, exportMs: t3 - t1, totalMs: t3 - t0, bytes: gif.length, triangles: chosen.puppet.mesh.triangles.length / 3 });
  deformation = chosen.puppet.deformation;
}
const median = (key: string) => results.map((r) => r[key]).sort((a, b) => a - b)[Math.floor(runs / 2)];
console.log(
  JSON.stringify(
    {
      bench: 'export 60 frames 512x512 gif (char1, wave, supersample 2)',
      frames: results[0].frames,
      deformation,
      triangles: results[0].triangles,
      runs,
      medianMs: { rigAndPose: +median('rigAndPoseMs').toFixed(1), render: +median('renderMs').toFixed(1), gif: +median('gifMs').toFixed(1), export: +median('exportMs').toFixed(1), total: +median('totalMs').toFixed(1) },
      targetMs: 2000,
      withinTarget: median('totalMs') <= 2000,
      bytes: results[0].bytes,
    },
    null,
    2,
  ),
);
