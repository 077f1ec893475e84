// inbetween against three.js and bezier-js on the same inputs, in one Node process:
// `node bench/peers.mjs` after ./scripts/build.sh. Prints a Markdown table and writes
// bench/peers.json.
import { writeFileSync } from "node:fs";
import * as THREE from "three";
import { Bezier } from "bezier-js";
import { core, median } from "./util.mjs";

const rows = [];
const row = (name, ours, peer, note) => rows.push({ name, ours, peer, ratio: peer / ours, note });

// The same uniform Catmull-Rom path (three's "catmullrom" with tension ½, phantom ends),
// through keys whose x increases steadily, so that the path never crosses itself and
// each point's parameter can be found again by Curve.nearest.
const K = Array.from({ length: 100 }, (_, i) => [10 * i, 150 * Math.sin(0.3 * i) + 40 * Math.sin(1.1 * i)]);
const curve = new core.Curve({ kind: "catmull-rom", points: K });
const three = new THREE.CatmullRomCurve3(K.map(([x, y]) => new THREE.Vector3(x, y, 0)), false, "catmullrom", 0.5);
{
  const a = curve.pointAt(0.37), b = three.getPoint(0.37);
  if (Math.hypot(a[0] - b.x, a[1] - b.y) > 1e-9) throw new Error("the two paths differ");
}

/** The relative spacing error of points along `curve`: max |Δs − L/(n−1)| / (L/(n−1)). */
function spacingError(pts) {
  const n = pts.length / 2;
  const step = curve.length() / (n - 1);
  let prev = 0, worst = 0;
  for (let k = 1; k < n; k++) {
    const { u } = curve.nearest([pts[2 * k], pts[2 * k + 1]]);
    const s = k === n - 1 ? curve.length() : curve.distanceAt(u);
    worst = Math.max(worst, Math.abs(s - prev - step) / step);
    prev = s;
  }
  return worst;
}

for (const n of [1000, 10000]) {
  let ours = null, theirs = null;
  const tOurs = median(() => (ours = curve.sampleEvenly(n)), 21, 3);
  // Both keep their arc-length tables between calls (three's default: 200 chords).
  const tThree = median(() => (theirs = three.getSpacedPoints(n - 1)), 21, 3);
  const flat = new Float64Array(theirs.flatMap((p) => [p.x, p.y]));
  row(`sampleEvenly(${n}) vs getSpacedPoints`, tOurs, tThree,
    `spacing error ${spacingError(ours).toExponential(1)} vs ${spacingError(flat).toExponential(1)}`);
}
{
  const n = 10000;
  const us = Array.from({ length: n }, (_, k) => k / (n - 1));
  const tOurs = median(() => { for (const u of us) curve.pointAtDistance(u * curve.length()); }, 9, 2);
  three.needsUpdate = true;
  three.getLengths();
  const tThree = median(() => { for (const u of us) three.getPointAt(u); }, 9, 2);
  row(`pointAtDistance ×${n} vs getPointAt`, tOurs, tThree, "a call per point");
  const distances = new Float64Array(us.map((u) => u * curve.length()));
  const tMany = median(() => curve.pointsAtDistances(distances), 9, 2);
  row(`pointsAtDistances(${n}) vs getPointAt ×${n}`, tMany, tThree, "one call");
}
{
  const n = 1_000_000;
  const tOurs = median(() => curve.sample(n), 9, 2);
  const tThree = median(() => three.getPoints(n - 1), 5, 1);
  row(`sample(${n}) vs getPoints`, tOurs, tThree, "");
}

// Length of single cubics: construction plus length, per cubic, against bezier-js.
let seed = 0x2545f491;
const rand = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
const cubics = Array.from({ length: 2000 }, (_, i) => {
  const s = [500, 300, 300, 2, 2e4][i % 5];
  const p = Array.from({ length: 4 }, () => [rand() * s, rand() * s]);
  if (i % 5 === 2) p[2] = [p[0][0], p[1][1]]; // near-cusps: inner points swapped
  return p;
});
let ourLens = [], theirLens = [];
const tOurs = median(() => {
  ourLens = cubics.map((p) => {
    const c = new core.Curve({ kind: "bezier", points: p });
    const l = c.length();
    c.free();
    return l;
  });
}, 7, 1);
const tBez = median(() => {
  theirLens = cubics.map((p) => new Bezier(p.flat()).length());
}, 7, 1);
const relErr = Math.max(...theirLens.map((l, i) => Math.abs(l - ourLens[i]) / ourLens[i]));
row(`length of ${cubics.length} cubics vs bezier-js length()`, tOurs, tBez, `bezier-js worst relative error ${relErr.toExponential(1)}`);

// Length of the whole path, each library building its curve afresh (three: 200 chords).
{
  let ours = 0, theirs = 0;
  const tOurs = median(() => {
    const c = new core.Curve({ kind: "catmull-rom", points: K });
    ours = c.length();
    c.free();
  }, 15, 3);
  const tThree = median(() => {
    theirs = new THREE.CatmullRomCurve3(K.map(([x, y]) => new THREE.Vector3(x, y, 0)), false, "catmullrom", 0.5).getLength();
  }, 15, 3);
  row("length() of the path vs getLength() (both built afresh)", tOurs, tThree, `three's relative error ${(Math.abs(theirs - ours) / ours).toExponential(1)}`);
}

// Single cubics: 100 points each (three's CubicBezierCurve.getPoints, bezier-js getLUT) and
// the nearest point to a point (bezier-js project), each building its curve per cubic.
{
  const V = (p) => new THREE.Vector2(p[0], p[1]);
  const tOurs = median(() => {
    for (const p of cubics) {
      const c = new core.Curve({ kind: "bezier", points: p });
      c.sample(100);
      c.free();
    }
  }, 7, 1);
  const tThree = median(() => {
    for (const p of cubics) new THREE.CubicBezierCurve(V(p[0]), V(p[1]), V(p[2]), V(p[3])).getPoints(99);
  }, 7, 1);
  row(`100 points of each of ${cubics.length} cubics vs three CubicBezierCurve.getPoints`, tOurs, tThree, "");
  const tLut = median(() => {
    for (const p of cubics) new Bezier(p.flat()).getLUT(99);
  }, 7, 1);
  row(`100 points of each of ${cubics.length} cubics vs bezier-js getLUT`, tOurs, tLut, "");
  const targets = cubics.map((p) => [p[0][0] + rand() * (p[3][0] - p[0][0]), p[1][1] + rand() * (p[2][1] - p[1][1])]);
  let ourD = [], theirD = [];
  const tNear = median(() => {
    ourD = cubics.map((p, i) => {
      const c = new core.Curve({ kind: "bezier", points: p });
      const d = c.nearest(targets[i]).distance;
      c.free();
      return d;
    });
  }, 7, 1);
  const tProject = median(() => {
    theirD = cubics.map((p, i) => new Bezier(p.flat()).project({ x: targets[i][0], y: targets[i][1] }));
  }, 7, 1);
  // The distance of the point bezier-js returns (its own `d` can be stale: at t = 1 it once
  // reported 2299.5 for a point 2666.0 away).
  theirD = theirD.map((q, i) => Math.hypot(q.x - targets[i][0], q.y - targets[i][1]));
  const worse = Math.max(...theirD.map((d, i) => (d - ourD[i]) / Math.max(ourD[i], 1e-300)));
  const better = Math.min(...theirD.map((d, i) => d - ourD[i]));
  row(`nearest point on each of ${cubics.length} cubics vs bezier-js project`, tNear, tProject,
    `bezier-js's point up to ${(100 * worse).toFixed(1)} % farther; never nearer by more than ${Math.max(0, -better).toExponential(1)}`);
}

console.log("| operation | inbetween (ms) | peer (ms) | peer / ours | note |");
console.log("| --- | ---: | ---: | ---: | --- |");
for (const r of rows) console.log(`| ${r.name} | ${r.ours.toFixed(3)} | ${r.peer.toFixed(3)} | ${r.ratio.toFixed(2)}× | ${r.note} |`);
writeFileSync(new URL("./peers.json", import.meta.url), JSON.stringify(rows, null, 2));
