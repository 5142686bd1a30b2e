// The elimination loop of approximate minimum degree on a quotient graph (see orderMinimumDegree.ts).
//
// Vocabulary: a *variable* is a not-yet-eliminated node; an *element* is an eliminated pivot k standing
// for the clique Lk of variables it joined. Node i's list in Ci[Cp[i] .. Cp[i] + len[i]) holds first its
// elen[i] adjacent elements, then its adjacent variables. Absorbed nodes and elements keep a flipped
// parent id in Cp (flip(i) = −i − 2), which later gives the assembly tree. nv[i] is the size of
// supervariable i (0 once absorbed; negated while i is in the new element Lk). w[e] holds, for element e
// during one pivot step, mark + |Le \ Lk| (0 marks a dead element).

/** The quotient graph and its degree lists: plain typed arrays plus a few counters. */
export interface AmdState {
  n: number;
  Cp: Int32Array;
  Ci: Int32Array;
  len: Int32Array;
  nv: Int32Array;
  next: Int32Array;
  head: Int32Array;
  last: Int32Array;
  hhead: Int32Array;
  elen: Int32Array;
  degree: Int32Array;
  w: Int32Array;
  cnz: number;
  mark: number;
  mindeg: number;
  nel: number;
  lemax: number;
}

const flip = (i: number): number => -i - 2;

/** Allocates the state for n nodes whose adjacency list lengths are `counts` (lists to be filled by the caller). */
export function createAmdState(n: number, counts: Int32Array): AmdState {
  const Cp = new Int32Array(n + 1);
  let cnz = 0;
  for (let i = 0; i < n; i++) {
    Cp[i] = cnz;
    cnz += counts[i];
  }
  const len = new Int32Array(n + 1);
  len.set(counts);
  // Elbow room so that new elements can be appended before the graph is compacted.
  const Ci = new Int32Array(cnz + Math.floor(cnz / 5) + 2 * n + 2);
  const state: AmdState = {
    n, Cp, Ci, len, cnz, mark: 0, mindeg: 0, nel: 0, lemax: 0,
    nv: new Int32Array(n + 1).fill(1), next: new Int32Array(n + 1).fill(-1), head: new Int32Array(n + 1).fill(-1),
    last: new Int32Array(n + 1).fill(-1), hhead: new Int32Array(n + 1).fill(-1), elen: new Int32Array(n + 1),
    degree: Int32Array.from(len), w: new Int32Array(n + 1).fill(1),
  };
  return state;
}

/** Runs the whole elimination: builds the degree lists, then picks pivots until every node is ordered. */
export function eliminateAll(s: AmdState): void {
  const { n, Cp, nv, next, head, last, elen, degree, w } = s;
  s.mark = clearMarks(0, 0, w, n);
  elen[n] = -2; // node n: a dead element, root of the tree that dense rows hang from
  Cp[n] = -1;
  w[n] = 0;
  const dense = Math.min(n - 2, Math.max(16, Math.floor(10 * Math.sqrt(n))));
  for (let i = 0; i < n; i++) {
    const d = degree[i];
    if (d === 0) {
      elen[i] = -2; // an isolated node is an element at once
      s.nel++;
      Cp[i] = -1;
      w[i] = 0;
    } else if (d > dense) {
      nv[i] = 0; // a dense row is ordered last, absorbed into node n
      elen[i] = -1;
      s.nel++;
      Cp[i] = flip(n);
      nv[n]++;
    } else {
      if (head[d] !== -1) last[head[d]] = i;
      next[i] = head[d];
      head[d] = i;
    }
  }
  while (s.nel < n) eliminatePivot(s);
}

/** One step: takes a variable of least approximate degree and turns it into an element. */
function eliminatePivot(s: AmdState): void {
  const { n, next, head, last, elen, nv } = s;
  let k = -1;
  while (s.mindeg < n && (k = head[s.mindeg]) === -1) s.mindeg++;
  if (next[k] !== -1) last[next[k]] = -1;
  head[s.mindeg] = next[k];
  const elenk = elen[k];
  s.nel += nv[k];
  if (elenk > 0 && s.cnz + s.mindeg >= s.Ci.length) compactGraph(s);
  const { pk1, pk2 } = buildElement(s, k, elenk);
  s.mark = clearMarks(s.mark, s.lemax, s.w, n);
  setDifferences(s, pk1, pk2);
  updateDegrees(s, k, pk1, pk2);
  s.lemax = Math.max(s.lemax, s.degree[k]);
  s.mark = clearMarks(s.mark + s.lemax, s.lemax, s.w, n);
  detectSupervariables(s, pk1, pk2);
  finalizeElement(s, k, elenk, pk1, pk2);
}

/** Garbage-collects Ci: slides every live list to the front, leaving the free space at the end. */
function compactGraph(s: AmdState): void {
  const { n, Cp, Ci, len } = s;
  for (let j = 0; j < n; j++) {
    const p = Cp[j];
    if (p < 0) continue;
    Cp[j] = Ci[p]; // keep the list's first entry, and mark its start with the owner's flipped id
    Ci[p] = flip(j);
  }
  let q = 0;
  for (let p = 0; p < s.cnz; ) {
    const j = flip(Ci[p++]);
    if (j < 0) continue;
    Ci[q] = Cp[j];
    Cp[j] = q++;
    for (let t = 0; t < len[j] - 1; t++) Ci[q++] = Ci[p++];
  }
  s.cnz = q;
}

/** Forms Lk: the union of the pivot's variables and the variables of its elements, which k absorbs. */
function buildElement(s: AmdState, k: number, elenk: number): { pk1: number; pk2: number } {
  const { Cp, Ci, len, nv, next, last, head, degree, w } = s;
  const nvk = nv[k];
  nv[k] = -nvk;
  let p = Cp[k];
  const pk1 = elenk === 0 ? p : s.cnz; // in place when k has no elements (Lk fits in k's own list)
  let pk2 = pk1;
  let dk = 0;
  for (let k1 = 1; k1 <= elenk + 1; k1++) {
    let e: number;
    let pj: number;
    let ln: number;
    if (k1 > elenk) {
      e = k;
      pj = p;
      ln = len[k] - elenk;
    } else {
      e = Ci[p++];
      pj = Cp[e];
      ln = len[e];
    }
    for (let k2 = 1; k2 <= ln; k2++) {
      const i = Ci[pj++];
      const nvi = nv[i];
      if (nvi <= 0) continue; // dead, or already in Lk
      dk += nvi;
      nv[i] = -nvi;
      Ci[pk2++] = i;
      if (next[i] !== -1) last[next[i]] = last[i];
      if (last[i] !== -1) next[last[i]] = next[i];
      else head[degree[i]] = next[i];
    }
    if (e !== k) {
      Cp[e] = flip(k);
      w[e] = 0;
    }
  }
  if (elenk !== 0) s.cnz = pk2;
  degree[k] = dk;
  Cp[k] = pk1;
  len[k] = pk2 - pk1;
  s.elen[k] = -2;
  return { pk1, pk2 };
}

/** For each element e next to Lk, leaves w[e] − mark = |Le \ Lk|. */
function setDifferences(s: AmdState, pk1: number, pk2: number): void {
  const { Cp, Ci, elen, nv, w, degree } = s;
  const mark = s.mark;
  for (let pk = pk1; pk < pk2; pk++) {
    const i = Ci[pk];
    const eln = elen[i];
    if (eln <= 0) continue;
    const nvi = -nv[i];
    const wnvi = mark - nvi;
    for (let p = Cp[i], end = Cp[i] + eln; p < end; p++) {
      const e = Ci[p];
      if (w[e] >= mark) w[e] -= nvi;
      else if (w[e] !== 0) w[e] = degree[e] + wnvi;
    }
  }
}

/**
 * Prunes each variable i of Lk (drops absorbed elements and variables now covered by k, puts k first),
 * bounds its external degree by the sum of set differences, and hashes its list for supervariable
 * detection. A variable left with nothing outside k is mass-eliminated into k.
 */
function updateDegrees(s: AmdState, k: number, pk1: number, pk2: number): void {
  const { n, Cp, Ci, len, elen, nv, w, degree, next, hhead, last } = s;
  const mark = s.mark;
  let dk = degree[k];
  for (let pk = pk1; pk < pk2; pk++) {
    const i = Ci[pk];
    const p1 = Cp[i];
    const p2 = p1 + elen[i] - 1;
    let pn = p1;
    let h = 0;
    let d = 0;
    for (let p = p1; p <= p2; p++) {
      const e = Ci[p];
      if (w[e] === 0) continue; // absorbed already
      const dext = w[e] - mark;
      if (dext > 0) {
        d += dext;
        Ci[pn++] = e;
        h += e;
      } else {
        Cp[e] = flip(k); // aggressive absorption: Le ⊆ Lk
        w[e] = 0;
      }
    }
    elen[i] = pn - p1 + 1;
    const p3 = pn;
    const p4 = p1 + len[i];
    for (let p = p2 + 1; p < p4; p++) {
      const j = Ci[p];
      const nvj = nv[j];
      if (nvj <= 0) continue; // dead, or in Lk (then covered by element k)
      d += nvj;
      Ci[pn++] = j;
      h += j;
    }
    if (d === 0) {
      Cp[i] = flip(k); // mass elimination: i is adjacent to nothing but k
      const nvi = -nv[i];
      dk -= nvi;
      nv[k] -= nvi; // nv[k] holds −|k| until the element is finalised
      s.nel += nvi;
      nv[i] = 0;
      elen[i] = -1;
    } else {
      degree[i] = Math.min(degree[i], d);
      Ci[pn] = Ci[p3]; // first variable to the end,
      Ci[p3] = Ci[p1]; // first element to the end of the elements,
      Ci[p1] = k; //      and k as the first element
      len[i] = pn - p1 + 1;
      h %= n;
      next[i] = hhead[h];
      hhead[h] = i;
      last[i] = h;
    }
  }
  degree[k] = dk;
}

/** Merges variables of Lk whose lists are identical (same hash bucket, same entries) into supervariables. */
function detectSupervariables(s: AmdState, pk1: number, pk2: number): void {
  const { Cp, Ci, len, elen, nv, w, next, hhead, last } = s;
  for (let pk = pk1; pk < pk2; pk++) {
    let i = Ci[pk];
    if (nv[i] >= 0) continue; // dead
    const h = last[i];
    i = hhead[h];
    hhead[h] = -1;
    for (; i !== -1 && next[i] !== -1; i = next[i], s.mark++) {
      const ln = len[i];
      const eln = elen[i];
      const mark = s.mark;
      for (let p = Cp[i] + 1; p <= Cp[i] + ln - 1; p++) w[Ci[p]] = mark;
      let jlast = i;
      for (let j = next[i]; j !== -1; ) {
        let same = len[j] === ln && elen[j] === eln;
        for (let p = Cp[j] + 1; same && p <= Cp[j] + ln - 1; p++) if (w[Ci[p]] !== mark) same = false;
        if (same) {
          Cp[j] = flip(i);
          nv[i] += nv[j];
          nv[j] = 0;
          elen[j] = -1;
          j = next[j];
          next[jlast] = j;
        } else {
          jlast = j;
          j = next[j];
        }
      }
    }
  }
}

/** Puts the surviving variables of Lk back in the degree lists with their new degrees, and closes element k. */
function finalizeElement(s: AmdState, k: number, elenk: number, pk1: number, pk2: number): void {
  const { n, Cp, Ci, len, nv, next, head, last, degree, w } = s;
  const dk = degree[k];
  let p = pk1;
  for (let pk = pk1; pk < pk2; pk++) {
    const i = Ci[pk];
    const nvi = -nv[i];
    if (nvi <= 0) continue;
    nv[i] = nvi;
    const d = Math.min(degree[i] + dk - nvi, n - s.nel - nvi);
    if (head[d] !== -1) last[head[d]] = i;
    next[i] = head[d];
    last[i] = -1;
    head[d] = i;
    s.mindeg = Math.min(s.mindeg, d);
    degree[i] = d;
    Ci[p++] = i;
  }
  nv[k] = -nv[k];
  len[k] = p - pk1;
  if (len[k] === 0) {
    Cp[k] = -1; // k is a root of the assembly tree
    w[k] = 0;
  }
  if (elenk !== 0) s.cnz = p;
}

/** Restarts the marks when they would grow too large, so that w[e] < mark holds for every live element. */
function clearMarks(mark: number, lemax: number, w: Int32Array, n: number): number {
  if (mark < 2 || mark + lemax > 0x3fffffff) {
    for (let k = 0; k < n; k++) if (w[k] !== 0) w[k] = 1;
    return 2;
  }
  return mark;
}
