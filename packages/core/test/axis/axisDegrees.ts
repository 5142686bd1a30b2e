// Test-only: end points (degree 1) and branch points (degree >= 3) of an axis.
import type { ChordalAxis } from '../../src/types.ts';

export function axisDegrees(axis: ChordalAxis): { ends: number[]; branches: number[]; degree: Uint32Array } {
  const degree = new Uint32Array(axis.vertices.length / 2);
  for (const v of axis.edges) degree[v]++;
  const ends: number[] = [];
  const branches: number[] = [];
  degree.forEach((d, v) => (d === 1 ? ends.push(v) : d >= 3 ? branches.push(v) : 0));
  return { ends, branches, degree };
}
