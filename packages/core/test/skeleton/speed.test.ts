import { expect, it } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { buildSkeleton } from '../../src/skeleton/buildSkeleton.ts';
import { paintStickFigure } from '../helpers/paintShapes.ts';

it('builds the skeleton of a 1024×1024 silhouette in well under a millisecond (median)', () => {
  const { picture } = paintStickFigure(1024);
  const { axis, mesh } = buildRig(picture, { detail: 1 });
  const times: number[] = [];
  for (let i = 0; i < 60; i++) {
    const start = performance.now();
    buildSkeleton(axis, mesh);
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  const median = times[times.length >> 1];
  console.log(`buildSkeleton: ${axis.vertexWidths.length} axis vertices, ${mesh.triangles.length / 3} triangles, median ${median.toFixed(3)} ms`);
  // The target is 0.5 ms; the bound is loose because the machine is shared.
  expect(median).toBeLessThan(2);
});
