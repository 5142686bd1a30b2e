import { buildSparseSymmetric } from '../solve/buildSparseSymmetric.ts';
import type { SparseHermitianMatrix } from '../solve/LDLTFactor.ts';
import type { SparseSymmetricMatrix } from '../types.ts';
import type { PinCoupling } from './ArapPrecomputation.ts';

/** The two ARAP systems over the free vertices (same pattern) and their couplings to the pins. */
export interface ArapSystems {
  readonly similarity: SparseHermitianMatrix;
  readonly rigid: SparseSymmetricMatrix;
  readonly similarityCoupling: PinCoupling;
  readonly rigidCoupling: PinCoupling;
}

/**
 * Assembles Igarashi et al.'s step-1 matrix G and step-2 matrix H, reduced to the free vertices.
 *
 * Step 1, in complex numbers z = x + iy: each corner of a triangle is predicted from the opposite edge as
 * z2 ≈ z0 + w·(z1 − z0) with w = (z2 − z0)/(z1 − z0) taken at rest (w = x01 + i·y01 in the paper's local
 * frame, multiplication by i being the paper's 90° rotation R). The error e = Σ αk·zk with
 * α = (w − 1, −w, 1) summed in squares over the three corners gives E1 = zᴴ·G·z, G = Σ αᴴα: Hermitian,
 * one complex entry per vertex pair, so the paper's 2n×2n real system is this n×n complex one.
 * Step 2: H is the unweighted edge Laplacian, each triangle adding its three edges (the paper's E2 for
 * the fitted triangles' edge vectors), separable in x and y. Both are emitted with the same (row, column)
 * triplets so that one symbolic analysis serves both factorisations.
 *
 * @param vertices Rest positions `[x0, y0, ...]`, image pixels.
 * @param triangles 3 vertex ids per triangle.
 * @param freeIndex Per vertex, its index among the free vertices or −1.
 * @param pinIndex Per vertex, its index among the pins or −1.
 * @param freeCount Number of free vertices.
 */
export function buildArapSystems(
  vertices: Float64Array,
  triangles: Uint32Array,
  freeIndex: Int32Array,
  pinIndex: Int32Array,
  freeCount: number,
): ArapSystems {
  const triangleCount = triangles.length / 3;
  const forms = similarityForms(vertices, triangles);
  const capacity = 6 * triangleCount;
  const rows = new Int32Array(capacity);
  const columns = new Int32Array(capacity);
  const source = new Int32Array(capacity); // index into `forms` of each triplet's G entry
  const laplacian = new Float64Array(capacity);
  const coupling = { free: new Int32Array(capacity), pin: new Int32Array(capacity), real: new Float64Array(capacity), imaginary: new Float64Array(capacity) };
  let count = 0;
  let couplingCount = 0;
  for (let t = 0; t < triangleCount; t++) {
    for (let pair = 0; pair < 6; pair++) {
      const k = pairRow[pair];
      const l = pairColumn[pair];
      const vk = triangles[3 * t + k];
      const vl = triangles[3 * t + l];
      const fk = freeIndex[vk];
      const fl = freeIndex[vl];
      const kl = 18 * t + 2 * (3 * k + l);
      const lk = 18 * t + 2 * (3 * l + k);
      if (fk >= 0 && fl >= 0) {
        rows[count] = fk >= fl ? fk : fl; // store G[row][col] with row ≥ col
        columns[count] = fk >= fl ? fl : fk;
        source[count] = fk >= fl ? kl : lk;
        laplacian[count] = k === l ? 2 : -1;
        count++;
      } else if (fk >= 0 && pinIndex[vl] >= 0) {
        addCoupling(coupling, couplingCount++, fk, pinIndex[vl], forms[kl], forms[kl + 1]);
      } else if (fl >= 0 && pinIndex[vk] >= 0) {
        addCoupling(coupling, couplingCount++, fl, pinIndex[vk], forms[lk], forms[lk + 1]);
      }
    }
  }
  const rigid = buildSparseSymmetric(freeCount, rows, columns, laplacian, count);
  const similarity = scatterHermitian(rigid, rows, columns, source, forms, count);
  const similarityCoupling = trimCoupling(coupling, couplingCount, false);
  const rigidCoupling = trimCoupling(coupling, couplingCount, true);
  return { similarity, rigid, similarityCoupling, rigidCoupling };
}

/** The six (row, column) corner pairs of a triangle's lower-triangle 3×3 block, diagonal included. */
const pairRow = [0, 1, 1, 2, 2, 2];
const pairColumn = [0, 0, 1, 0, 1, 2];

/** Sums each triplet's complex G entry into the slot of the (already built) pattern that holds it. */
function scatterHermitian(
  pattern: SparseSymmetricMatrix,
  rows: Int32Array,
  columns: Int32Array,
  source: Int32Array,
  forms: Float64Array,
  count: number,
): SparseHermitianMatrix {
  const { columnStarts, rowIndices } = pattern;
  const real = new Float64Array(rowIndices.length);
  const imaginary = new Float64Array(rowIndices.length);
  for (let t = 0; t < count; t++) {
    const r = rows[t];
    let p = columnStarts[columns[t]];
    while (rowIndices[p] !== r) p++; // columns hold ~7 entries: a scan beats a binary search
    real[p] += forms[source[t]];
    imaginary[p] += forms[source[t] + 1];
  }
  return { size: pattern.size, columnStarts, rowIndices, values: real, imaginary };
}

/**
 * Per triangle, its 3×3 Hermitian form Σ αᴴα over its three corners: 18 numbers, entry (k, l) as
 * (re, im) at 18t + 2(3k + l).
 */
function similarityForms(vertices: Float64Array, triangles: Uint32Array): Float64Array {
  const count = triangles.length / 3;
  const forms = new Float64Array(18 * count);
  const alpha = new Float64Array(6); // α for corners 0..2 as (re, im)
  for (let t = 0; t < count; t++) {
    for (let c = 0; c < 3; c++) {
      const i1 = c === 2 ? 0 : c + 1;
      const i2 = c === 0 ? 2 : c - 1;
      const v0 = triangles[3 * t + c];
      const v1 = triangles[3 * t + i1];
      const v2 = triangles[3 * t + i2];
      const ex = vertices[2 * v1] - vertices[2 * v0];
      const ey = vertices[2 * v1 + 1] - vertices[2 * v0 + 1];
      const dx = vertices[2 * v2] - vertices[2 * v0];
      const dy = vertices[2 * v2 + 1] - vertices[2 * v0 + 1];
      const e2 = ex * ex + ey * ey;
      if (!(e2 > 0)) continue; // a zero-length edge predicts nothing
      const wr = (dx * ex + dy * ey) / e2; // w = d / e = d·conj(e) / |e|²
      const wi = (dy * ex - dx * ey) / e2;
      alpha[2 * c] = wr - 1;
      alpha[2 * c + 1] = wi;
      alpha[2 * i1] = -wr;
      alpha[2 * i1 + 1] = -wi;
      alpha[2 * i2] = 1;
      alpha[2 * i2 + 1] = 0;
      for (let k = 0; k < 3; k++) {
        const ar = alpha[2 * k];
        const ai = alpha[2 * k + 1];
        for (let l = 0; l < 3; l++) {
          const at = 18 * t + 2 * (3 * k + l);
          forms[at] += ar * alpha[2 * l] + ai * alpha[2 * l + 1]; // conj(αk)·αl
          forms[at + 1] += ar * alpha[2 * l + 1] - ai * alpha[2 * l];
        }
      }
    }
  }
  return forms;
}

function addCoupling(c: { free: Int32Array; pin: Int32Array; real: Float64Array; imaginary: Float64Array }, at: number, free: number, pin: number, re: number, im: number): void {
  c.free[at] = free;
  c.pin[at] = pin;
  c.real[at] = re;
  c.imaginary[at] = im;
}

/** Copies the first `count` couplings; for the rigid system every coupling is one Laplacian edge entry (−1). */
function trimCoupling(c: PinCoupling, count: number, rigid: boolean): PinCoupling {
  return {
    free: c.free.slice(0, count),
    pin: c.pin.slice(0, count),
    real: rigid ? new Float64Array(count).fill(-1) : c.real.slice(0, count),
    imaginary: rigid ? new Float64Array(count) : c.imaginary.slice(0, count),
  };
}
