// dragWithPins (the CLI's `pose --drag`): ARAP with the pins and the dragged vertex held, then what ARAP folds unfolded.
import { describe, it, expect } from 'vitest';
import { starMesh } from '../arap/meshes.ts';
import { precomputeArap } from '../../src/arap/precomputeArap.ts';
import { solveArap } from '../../src/arap/solveArap.ts';
import { dragWithPins } from '../../src/posing/dragWithPins.ts';
import { foldedTriangles } from '../../src/export/foldedTriangles.ts';

const mesh = starMesh(3000);

/** Triangles whose area changed sign or vanished (`foldedTriangles` with no crushing allowance). */
const foldedCount = (p: Float64Array) => foldedTriangles(mesh, p, Number.MIN_VALUE);

/** ARAP alone for the same handles and targets. */
function arapAlone(handles: Int32Array, tx: number, ty: number): Float64Array {
  const targets = new Float64Array(2 * handles.length);
  handles.forEach((v, k) => targets.set([mesh.vertices[2 * v], mesh.vertices[2 * v + 1]], 2 * k));
  targets.set([tx, ty], targets.length - 2);
  return solveArap(precomputeArap(mesh, handles), targets);
}

describe('dragWithPins', () => {
  it('an arm tip of the star dragged across the body: the handles exact, fewer folds than ARAP alone (printed), and a drag ARAP does not fold left as ARAP gives it', () => {
    const pins = Float64Array.of(500, 500, 300, 200);
    let alone = 0;
    let untangled = 0;
    for (const [tx, ty] of [[700, 500], [500, 520], [300, 500], [100, 500], [480, 480], [500, 100]]) {
      const { vertices, handles } = dragWithPins(mesh, pins, 940, 500, tx, ty);
      const arap = arapAlone(handles, tx, ty);
      const [before, after] = [foldedCount(arap), foldedCount(vertices)];
      expect(after).toBeLessThanOrEqual(before);
      alone += before;
      untangled += after;
      const dragged = handles[handles.length - 1];
      expect([vertices[2 * dragged], vertices[2 * dragged + 1]]).toEqual([tx, ty]);
      for (const v of handles) {
        expect(vertices[2 * v]).toBe(arap[2 * v]);
        expect(vertices[2 * v + 1]).toBe(arap[2 * v + 1]);
      }
      if (before === 0) expect(Array.from(vertices)).toEqual(Array.from(arap));
    }
    console.log(`star arm tip dragged to 6 targets: ARAP alone folds ${alone} triangles, untangled ${untangled}`);
    // Measured: 23 against 3.
    expect(untangled).toBeLessThan(alone / 3);
  });
});
