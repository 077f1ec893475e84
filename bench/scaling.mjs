// inbetween against three.js, d3-shape, bezier-easing and GSAP at sizes from 10 to 100,000 keys, in
// one Node process: `node bench/scaling.mjs` after ./scripts/build.sh. Prints the ratios
// (peer time / ours), writes bench/scaling.json and draws bench/scaling.svg (time
// against keys, log-log).
import { writeFileSync } from "node:fs";
import * as THREE from "three";
import { line, curveCatmullRom } from "d3-shape";
import BezierEasing from "bezier-easing";
import { gsap } from "gsap";
import { CustomEase } from "gsap/CustomEase";
import { core, median } from "./util.mjs";

const keysOf = (n) => Array.from({ length: n }, (_, i) => [10 * i, 150 * Math.sin(0.3 * i) + 40 * Math.sin(1.1 * i)]);

/** A canvas-path recorder for d3-shape: counts the commands it is given. */
class Recorder {
  constructor() { this.n = 0; }
  moveTo() { this.n++; }
  lineTo() { this.n++; }
  bezierCurveTo() { this.n++; }
  closePath() { this.n++; }
}

const sizes = [10, 100, 1000, 10000, 100000];
const results = [];
for (const n of sizes) {
  const keys = keysOf(n);
  const runs = n >= 10000 ? 5 : 15;
  const row = { keys: n };
  // Build the curve and sample 10 points per key.
  row.sample = {
    ours: median(() => { const c = new core.Curve({ kind: "catmull-rom", points: keys }); c.sample(10 * n); c.free(); }, runs, 1),
    three: median(() => new THREE.CatmullRomCurve3(keys.map(([x, y]) => new THREE.Vector3(x, y, 0)), false, "catmullrom", 0.5).getPoints(10 * n), runs, 1),
  };
  // Build the curve into a path of cubic Béziers (what a canvas or SVG draws).
  row.path = {
    ours: median(() => { const c = new core.Curve({ kind: "catmull-rom", points: keys }); c.toBezier(); c.free(); }, runs, 1),
    d3: median(() => line().curve(curveCatmullRom.alpha(0)).context(new Recorder())(keys), runs, 1),
  };
  // Equally spaced points, 10 per key.
  row.even = {
    ours: median(() => { const c = new core.Curve({ kind: "catmull-rom", points: keys }); c.sampleEvenly(10 * n); c.free(); }, runs, 1),
    three: median(() => new THREE.CatmullRomCurve3(keys.map(([x, y]) => new THREE.Vector3(x, y, 0)), false, "catmullrom", 0.5).getSpacedPoints(10 * n), runs, 1),
  };
  results.push(row);
}

// Cubic-bezier easing: 1,000,000 evaluations of CSS's `ease`, cubic-bezier(0.25, 0.1, 0.25, 1),
// and each library's largest error against ours (which solves x(s) = τ to 1e-15).
gsap.registerPlugin(CustomEase);
const N = 1_000_000;
const ease = BezierEasing(0.25, 0.1, 0.25, 1);
const gsapEase = CustomEase.create("css-ease", "M0,0 C0.25,0.1 0.25,1 1,1");
let sink = 0;
const exact = core.sampleEase({ cubicBezier: [0.25, 0.1, 0.25, 1] }, N);
const worst = (f) => exact.reduce((m, y, k) => Math.max(m, Math.abs(f(k / (N - 1)) - y)), 0);
const easing = {
  ours: median(() => (sink += core.sampleEase({ cubicBezier: [0.25, 0.1, 0.25, 1] }, N)[N >> 1]), 9, 2),
  bezierEasing: median(() => { for (let k = 0; k < N; k++) sink += ease(k / (N - 1)); }, 9, 2),
  gsap: median(() => { for (let k = 0; k < N; k++) sink += gsapEase(k / (N - 1)); }, 9, 2),
  bezierEasingError: worst(ease),
  gsapError: worst(gsapEase),
};

console.log("| keys | sample 10/key: three / ours | path: d3-shape / ours | evenly 10/key: three / ours |");
console.log("| ---: | ---: | ---: | ---: |");
for (const r of results) {
  const f = (a, b) => `${(a / b).toFixed(2)}× (${b.toFixed(2)} ms)`;
  console.log(`| ${r.keys} | ${f(r.sample.three, r.sample.ours)} | ${f(r.path.d3, r.path.ours)} | ${f(r.even.three, r.even.ours)} |`);
}
console.log(`cubic-bezier easing, 1,000,000 values (ours ${easing.ours.toFixed(1)} ms): ` +
  `bezier-easing / ours = ${(easing.bezierEasing / easing.ours).toFixed(2)}× (its error ${easing.bezierEasingError.toExponential(1)}), ` +
  `GSAP CustomEase / ours = ${(easing.gsap / easing.ours).toFixed(2)}× (its error ${easing.gsapError.toExponential(1)})`);
writeFileSync(new URL("./scaling.json", import.meta.url), JSON.stringify({ results, easing }, null, 2));

// The chart: milliseconds against keys, log-log, one line per library and operation.
const series = [
  ["inbetween sample", (r) => r.sample.ours, "#2458d6", ""],
  ["three getPoints", (r) => r.sample.three, "#2458d6", "6 4"],
  ["inbetween toBezier", (r) => r.path.ours, "#1f8a4c", ""],
  ["d3-shape path", (r) => r.path.d3, "#1f8a4c", "6 4"],
  ["inbetween sampleEvenly", (r) => r.even.ours, "#c93a24", ""],
  ["three getSpacedPoints", (r) => r.even.three, "#c93a24", "6 4"],
];
const W = 640, H = 380, L = 60, B = 40;
const lx = (n) => L + ((Math.log10(n) - 1) / 4) * (W - L - 170);
const all = results.flatMap((r) => series.map(([, f]) => f(r)));
const [lo, hi] = [Math.log10(Math.min(...all)), Math.log10(Math.max(...all))];
const ly = (ms) => H - B - ((Math.log10(ms) - lo) / (hi - lo)) * (H - B - 20);
let svg = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">\n`;
svg += `<rect width="${W}" height="${H}" fill="white"/>\n`;
for (const n of sizes) svg += `<text x="${lx(n)}" y="${H - 20}" text-anchor="middle">${n}</text>\n`;
svg += `<text x="${(L + W - 170) / 2}" y="${H - 5}" text-anchor="middle">keys</text>\n`;
for (let e = Math.ceil(lo); e <= Math.floor(hi); e++) svg += `<text x="${L - 6}" y="${ly(10 ** e) + 4}" text-anchor="end">${10 ** e} ms</text>\n`;
series.forEach(([name, f, color, dash], k) => {
  const pts = results.map((r) => `${lx(r.keys).toFixed(1)},${ly(f(r)).toFixed(1)}`).join(" ");
  svg += `<polyline points="${pts}" fill="none" stroke="${color}" stroke-width="2" stroke-dasharray="${dash}"/>\n`;
  svg += `<line x1="${W - 160}" x2="${W - 135}" y1="${30 + 16 * k}" y2="${30 + 16 * k}" stroke="${color}" stroke-width="2" stroke-dasharray="${dash}"/>`;
  svg += `<text x="${W - 130}" y="${34 + 16 * k}">${name}</text>\n`;
});
svg += "</svg>\n";
writeFileSync(new URL("./scaling.svg", import.meta.url), svg);
if (Number.isNaN(sink)) console.log(sink);
