import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import { traceContours } from '/work/main/packages/core/src/contour/traceContours.ts';
import { simplifyContour } from '/work/main/packages/core/src/polygon/simplifyContour.ts';
import { emptyMask, paintRect, paintDisc, rng, neckedDiscs, diagonalBridge, bigSilhouette } from '/work/main/packages/core/test/contour/shapes.ts';
import { kenneyMask } from '/work/main/packages/core/test/contour/kenneyMask.ts';
import { loadMask, drawingPath, kenneyNames, drawingNames } from '/work/main/packages/core/test/helpers/loadPicture.ts';
function cdt(p: Float64Array) { const d = new Delaunator(p); const c = new Constrainautor(d); const n=p.length/2; for (let i=0;i<n;i++) c.constrainOne(i,(i+1)%n); return d; }
let fails = 0, total = 0;
const check = (c: any, tag: string) => { for (const d of [0, 0.25, 0.5, 0.75, 1]) { let s; try { s = simplifyContour(c, {detail: d}); } catch (e: any) { if (e.code !== 'TOO_FEW_POINTS') console.log('simplify fail', tag, e.message); continue; } total++; try { cdt(s.points); } catch (e: any) { fails++; if (fails < 15) console.log('cdt fail', tag, d, e.message); } } };
for (let seed = 0; seed < 600; seed++) {
  const r = rng(seed); const w = 20 + Math.floor(r()*60); const mm = emptyMask(w, w);
  for (let k=0;k<4;k++) paintDisc(mm, r()*w, r()*w, 1+r()*w*0.2);
  for (let k=0;k<6;k++) { const x=Math.floor(r()*w), y=Math.floor(r()*w); paintRect(mm, x, y, x+Math.floor(r()*w/2)+1, y+1); paintRect(mm, x, y, x+1, y+Math.floor(r()*w/2)+1); }
  const t = traceContours(mm);
  for (const c of [t.outer, ...t.holes]) check(c, 'seed'+seed);
}
for (const k of kenneyNames) { const t = traceContours(await kenneyMask(k)); for (const c of [t.outer, ...t.holes]) check(c, k); }
for (const k of drawingNames) { const t = traceContours(await loadMask(drawingPath(k, 'mask.png'))); for (const c of [t.outer, ...t.holes]) check(c, k); }
check(traceContours(neckedDiscs(3)).outer, 'neck'); check(traceContours(diagonalBridge()).outer, 'diag'); check(traceContours(bigSilhouette()).outer, 'big');
console.log('total', total, 'cdt fails', fails);
