import { buildRigFromStroke } from '../../../core/src/pipeline/buildRig.ts';
import type { PipelineService } from '../../src/editor/PipelineService.ts';
import { toEditorError } from '../../src/editor/PipelineService.ts';
import type { RigData } from '../../src/model/types.ts';
import { scaleRig } from '../../src/worker/scaleRig.ts';

/** A pipeline that runs core in-process on strokes (the page uses the worker instead). */
export function strokePipeline(): PipelineService & { calls: number } {
  const service = {
    calls: 0,
    rigForPicture(): Promise<RigData> {
      return Promise.reject({ code: 'NO_FOREGROUND', message: 'no character found' });
    },
    rigForStroke(points: Float64Array, width: number, height: number, detail: number): Promise<RigData> {
      service.calls++;
      try {
        return Promise.resolve(scaleRig(buildRigFromStroke(points, width, height, { detail }), width, height, [255, 255, 255]));
      } catch (e) {
        return Promise.reject(toEditorError(e));
      }
    },
  };
  return service;
}

/** A plus-shaped figure centred on (cx, cy): four arms `len` long and `w` wide, outline sampled every pixel. */
export function crossStroke(cx = 300, cy = 300, len = 150, w = 40): Float64Array {
  const h = w / 2;
  const corners = [
    [cx - h, cy - h - len], [cx + h, cy - h - len], [cx + h, cy - h], [cx + h + len, cy - h], [cx + h + len, cy + h],
    [cx + h, cy + h], [cx + h, cy + h + len], [cx - h, cy + h + len], [cx - h, cy + h], [cx - h - len, cy + h],
    [cx - h - len, cy - h], [cx - h, cy - h],
  ];
  const out: number[] = [];
  for (let i = 0; i < corners.length; i++) {
    const [ax, ay] = corners[i];
    const [bx, by] = corners[(i + 1) % corners.length];
    const n = Math.ceil(Math.hypot(bx - ax, by - ay));
    for (let k = 0; k < n; k++) out.push(ax + ((bx - ax) * k) / n, ay + ((by - ay) * k) / n);
  }
  return Float64Array.from(out);
}
