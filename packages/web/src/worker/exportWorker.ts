/// <reference lib="webworker" />
// Exports run here, one worker per export, so the page never freezes and Cancel is `terminate()`.
// The steps mirror the CLI's `hone export` (packages/cli/src/commands/export.ts).
import { buildRig } from '../../../core/src/pipeline/buildRig.ts';
import type { Animation } from '../../../core/src/animate/Animation.ts';
import type { Mask, Picture } from '../../../core/src/types.ts';
import type { RigData } from '../model/types.ts';
import { scaleMask, scaleRig } from './scaleRig.ts';
import { chooseDeformation } from '../../../core/src/export/chooseDeformation.ts';
import { cutoutTexture } from '../../../core/src/export/cutoutTexture.ts';
import { fitLayout } from '../../../core/src/export/fitLayout.ts';
import { renderFrame } from '../../../core/src/export/renderFrame.ts';
import { encodeGif } from '../../../core/src/export/encodeGif.ts';
import { encodeApng } from '../../../core/src/export/encodeApng.ts';
import { encodePng } from '../../../core/src/export/encodePng.ts';
import { encodePngSequence } from '../../../core/src/export/encodePngSequence.ts';
import { encodeSpriteSheet } from '../../../core/src/export/encodeSpriteSheet.ts';
import { encodeGlb } from '../../../core/src/export/encodeGlb.ts';
import { toEditorError } from '../editor/PipelineService.ts';
import type { ExportFile, ExportMessage, ExportRequest } from './exportProtocol.ts';

const post = (m: ExportMessage, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = async (event: MessageEvent<ExportRequest>) => {
  const start = performance.now();
  try {
    const { files, note } = await runExport(event.data);
    post({ type: 'done', files, note, ms: performance.now() - start }, files.map((f) => f.bytes.buffer as ArrayBuffer));
  } catch (e) {
    post({ type: 'error', error: toEditorError(e) });
  }
};

async function runExport(req: ExportRequest): Promise<{ files: ExportFile[]; note?: string }> {
  post({ type: 'progress', done: 0, total: 1, stage: 'Building the puppet' });
  const { rig, picture, mask, animation, radius } = fullSizeRig(req);
  // A glTF skin holds blend weights, not the jointed seams (solved each frame): it gets smooth or rigid, as chosen.
  const jointedGltf = req.format === 'gltf' && req.deformation === 'jointed';
  const asked = req.deformation === 'rigid' || (req.deformation === 'jointed' && !jointedGltf) ? req.deformation : undefined;
  const chosen = chooseDeformation(rig, animation, { ...(req.root !== undefined ? { root: req.root } : {}), ...(req.limits ? { limits: req.limits } : {}), ...(asked ? { deformation: asked } : {}) });
  // Rigid parts asked for are what the preview showed: nothing to explain.
  const reason = chosen.reason ?? (jointedGltf ? 'smooth skinning used' : undefined);
  const note = req.deformation === 'rigid' ? undefined : jointedGltf ? `a glTF skin cannot hold the jointed seams: ${reason}` : reason;
  const texture = cutoutTexture(picture, mask, radius);
  if (req.format === 'gltf') {
    const glb = await encodeGlb(chosen.puppet, animation, encodePng(texture), { width: picture.width, height: picture.height });
    return { files: [{ name: `${req.name}.glb`, type: 'model/gltf-binary', bytes: glb }], note };
  }
  const layout = fitLayout(chosen.frames.bounds, req.size ?? {});
  const background = req.background === 'transparent' ? 'transparent' : ([...req.background] as [number, number, number]);
  const count = chosen.frames.vertices.length;
  const frames: Picture[] = [];
  for (let i = 0; i < count; i++) {
    frames.push(renderFrame(texture, chosen.puppet.mesh.vertices, chosen.frames.vertices[i], chosen.puppet.mesh.triangles, layout, { background }, chosen.frames.references[i]));
    post({ type: 'progress', done: i + 1, total: count, stage: 'Rendering frames' });
  }
  post({ type: 'progress', done: count, total: count, stage: 'Encoding' });
  return { files: encode(req, frames, animation), note };
}

function encode(req: ExportRequest, frames: Picture[], animation: Animation): ExportFile[] {
  const { name } = req;
  switch (req.format) {
    case 'gif':
      return [{ name: `${name}.gif`, type: 'image/gif', bytes: encodeGif(frames, { fps: animation.fps, loop: animation.loop }) }];
    case 'apng':
      return [{ name: `${name}.png`, type: 'image/apng', bytes: encodeApng(frames, animation.fps) }];
    case 'png-sequence':
      return encodePngSequence(frames).map((bytes, i) => ({ name: `${name}-${String(i + 1).padStart(4, '0')}.png`, type: 'image/png', bytes }));
    default: {
      const { png, atlas } = encodeSpriteSheet(frames, { name, image: `${name}.png`, fps: animation.fps });
      return [
        { name: `${name}.png`, type: 'image/png', bytes: png },
        { name: `${name}.json`, type: 'application/json', bytes: new TextEncoder().encode(`${JSON.stringify(atlas, null, 2)}\n`) },
      ];
    }
  }
}

/**
 * The rig the editor shows, at the picture's full size: built on the analysis copy (same detail, so the same
 * skeleton and bone ids as the editor's) and scaled up (`scaleRig`, `scaleMask`), the texture being the full picture.
 * Without a full-size bitmap the analysis copy is the texture and the animation is scaled down to it instead.
 */
function fullSizeRig(req: ExportRequest): { rig: { mesh: RigData['mesh']; skeleton: RigData['skeleton'] }; picture: Picture; mask: Mask; animation: Animation; radius: number } {
  const analysed = pictureOf(req.bitmap);
  const built = buildRig(analysed, { detail: req.detail });
  if (!built.mask) throw { code: 'INTERNAL', message: 'the picture has no mask' };
  if (!req.full) return { rig: built, picture: analysed, mask: built.mask, animation: scaledAnimation(req.animation, analysed.width / req.fullWidth, analysed.height / req.fullHeight), radius: 1 };
  const picture = pictureOf(req.full);
  const rig = scaleRig(built, picture.width, picture.height, [0, 0, 0]);
  // The analysis mask scaled up has its edge up to half an analysis pixel off: the cut-out keeps that much more.
  const radius = Math.max(1, Math.ceil(picture.width / analysed.width));
  return { rig, picture, mask: scaleMask(built.mask, picture.width, picture.height), animation: req.animation, radius };
}

/** Straight RGBA pixels of a bitmap (getImageData un-premultiplies). */
function pictureOf(bitmap: ImageBitmap): Picture {
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const g = canvas.getContext('2d', { willReadFrequently: true })!;
  g.drawImage(bitmap, 0, 0);
  bitmap.close();
  return { width: canvas.width, height: canvas.height, data: g.getImageData(0, 0, canvas.width, canvas.height).data };
}

/** The animation with its pixel values (figure pivot and offsets, IK and pin targets, pin anchors) moved from full-size to analysis pixels. */
function scaledAnimation(a: Animation, sx: number, sy: number): Animation {
  if (sx === 1 && sy === 1) return a;
  const at = (x: number, y: number): [number, number] => [(x + 0.5) * sx - 0.5, (y + 0.5) * sy - 0.5];
  const track = (t: Animation['pins'][number]) => ({
    ...t,
    keys: t.keys.map((k) => ({ ...k, ...pointOf(at(k.x, k.y)) })),
    ...(t.anchor ? { anchor: at(t.anchor[0], t.anchor[1]) } : {}),
  });
  return {
    ...a,
    figurePivot: at(a.figurePivot[0], a.figurePivot[1]),
    figure: a.figure.map((k) => ({ ...k, x: k.x * sx, y: k.y * sy })),
    ikTargets: a.ikTargets.map(track),
    pins: a.pins.map(track),
  };
}

function pointOf([x, y]: [number, number]): { x: number; y: number } {
  return { x, y };
}
