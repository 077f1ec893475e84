// Track in Node against the same rules written in plain JS: `node bench/track.mjs` after
// ./scripts/build.sh. Writes bench/track.json.
//
// For 10 to 100,000 keys at uneven times, two kinds of track, as benches/track.rs makes
// them: monotone (PCHIP) handles — cubics in time, no solve — and free Bézier handles of
// random lengths — a time cubic to solve per value. Each is evaluated by
// * ours: `new Track(spec)` once, then `valueAt` at 10,000 random times (one call each) and
//   `sample` of 100,000 evenly spaced times (one call, a new array each time), and
//   `sampleView` of the same (no new array: a view of wasm memory, read at once);
// * JS, straightforward: the same rules in plain JS, a binary search for the stretch and
//   then the stretch's cubic; Bézier stretches solved as Blender's `fcurve_eval_keyframes`
//   does (`BKE_fcurve_bezt_binarysearch_index`, then the time cubic's root by Cardano's
//   formula, `solve_cubic` in `fcurve.cc`), every value on its own;
// and the answers of both are compared (they must agree to 1e-9 of the values' range).
// `sample` is timed against the JS loop filling a new Float64Array, `sampleView` against it
// filling one reused array: each pair allocates alike. The median of 31 runs after 10
// (V8 moves a hot wasm function to its optimising tier after a few calls).
import { writeFileSync } from "node:fs";
import { core, median } from "./util.mjs";

/** Deterministic [0, 1) (mulberry32). */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function spec(n, bezier, random) {
  let t = 0;
  const times = Array.from({ length: n }, () => (t += 0.2 + random()));
  const keys = times.map((time, i) => {
    const key = { time, value: 200 * random() - 100 };
    if (!bezier) return key;
    const dt0 = i > 0 ? time - times[i - 1] : 1;
    const dt1 = i + 1 < n ? times[i + 1] - time : 1;
    // Each handle at most half its stretch: no correction, as the JS below assumes.
    return { ...key, handles: "free", in: [-0.5 * dt0 * random(), 100 * random() - 50], out: [0.5 * dt1 * random(), 100 * random() - 50] };
  });
  return bezier ? { keys } : { keys, handles: "monotone" };
}

/** The same track in plain JS: control points per stretch, found as the core's rules say. */
function plain(s) {
  const k = s.keys;
  const n = k.length;
  const t = Float64Array.from(k, (key) => key.time);
  const v = Float64Array.from(k, (key) => key.value);
  // Per stretch i: the control values y1, y2 and times x1, x2.
  const x1 = new Float64Array(n), x2 = new Float64Array(n), y1 = new Float64Array(n), y2 = new Float64Array(n);
  if (s.handles === "monotone") {
    // PCHIP (Fritsch–Butland), as scipy: interior slopes the weighted harmonic mean,
    // ends the three-point formula.
    const h = (i) => t[i + 1] - t[i];
    const d = (i) => (v[i + 1] - v[i]) / h(i);
    const m = new Float64Array(n);
    for (let i = 1; i < n - 1; i++) {
      const [d0, d1] = [d(i - 1), d(i)];
      if (d0 * d1 <= 0) continue;
      const [w1, w2] = [2 * h(i) + h(i - 1), h(i) + 2 * h(i - 1)];
      m[i] = (w1 + w2) / (w1 / d0 + w2 / d1);
    }
    const end = (h0, h1, d0, d1) => {
      let e = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
      if (Math.sign(e) !== Math.sign(d0)) e = 0;
      else if (Math.sign(d0) !== Math.sign(d1) && Math.abs(e) > Math.abs(3 * d0)) e = 3 * d0;
      return e;
    };
    if (n > 2) {
      m[0] = end(h(0), h(1), d(0), d(1));
      m[n - 1] = end(h(n - 2), h(n - 3), d(n - 2), d(n - 3));
    } else if (n === 2) m[0] = m[1] = d(0);
    for (let i = 0; i + 1 < n; i++) {
      const dt = h(i);
      x1[i] = t[i] + dt / 3;
      x2[i] = t[i + 1] - dt / 3;
      y1[i] = v[i] + (m[i] * dt) / 3;
      y2[i] = v[i + 1] - (m[i + 1] * dt) / 3;
    }
  } else {
    for (let i = 0; i + 1 < n; i++) {
      x1[i] = t[i] + k[i].out[0];
      y1[i] = v[i] + k[i].out[1];
      x2[i] = t[i + 1] + k[i + 1].in[0];
      y2[i] = v[i + 1] + k[i + 1].in[1];
    }
  }
  const thirds = s.handles === "monotone";
  return function valueAt(time) {
    if (time <= t[0]) return v[0];
    if (time >= t[n - 1]) return v[n - 1];
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid;
      else hi = mid;
    }
    const i = lo;
    const [p0, p3] = [t[i], t[i + 1]];
    let u;
    if (thirds) u = (time - p0) / (p3 - p0);
    else u = cubicRoot(p0 - time, x1[i] - time, x2[i] - time, p3 - time);
    const w = 1 - u;
    return w * w * w * v[i] + 3 * u * w * w * y1[i] + 3 * u * u * w * y2[i] + u * u * u * v[i + 1];
  };
}

/** The parameter in [0, 1] where the Bézier with control values q0..q3 (q0 ≤ 0 ≤ q3) is 0:
 * its power form's real root in [0, 1], by Cardano's formula as Blender's `solve_cubic`,
 * then two Newton steps (Cardano alone was measured 1e-5 off near double roots). */
function cubicRoot(q0, q1, q2, q3) {
  const c0 = q0, c1 = 3 * (q1 - q0), c2 = 3 * (q0 - 2 * q1 + q2), c3 = q3 - q0 + 3 * (q1 - q2);
  let s = cardano(c0, c1, c2, c3);
  for (let i = 0; i < 2; i++) {
    const d = (3 * c3 * s + 2 * c2) * s + c1;
    if (d > 0) s = Math.min(1, Math.max(0, s - (((c3 * s + c2) * s + c1) * s + c0) / d));
  }
  return s;
}

function cardano(c0, c1, c2, c3) {
  const inside = (x) => x >= -1e-12 && x <= 1 + 1e-12;
  const clamp = (x) => Math.min(1, Math.max(0, x));
  if (Math.abs(c3) > 1e-14) {
    const a = c2 / c3, b = c1 / c3, c = c0 / c3;
    const p = b - (a * a) / 3, q = (2 * a * a * a) / 27 - (a * b) / 3 + c;
    const disc = (q * q) / 4 + (p * p * p) / 27;
    if (disc > 0) {
      const s = Math.sqrt(disc);
      return clamp(Math.cbrt(-q / 2 + s) + Math.cbrt(-q / 2 - s) - a / 3);
    }
    const r = Math.sqrt(-p / 3), phi = Math.acos(Math.max(-1, Math.min(1, (3 * q) / (2 * p * r))));
    for (const k of [0, 1, 2]) {
      const x = 2 * r * Math.cos(phi / 3 - (2 * Math.PI * k) / 3) - a / 3;
      if (inside(x)) return clamp(x);
    }
    return 0;
  }
  if (Math.abs(c2) > 1e-14) {
    const disc = Math.sqrt(Math.max(0, c1 * c1 - 4 * c2 * c0));
    const x = (-c1 + disc) / (2 * c2);
    return clamp(inside(x) ? x : (-c1 - disc) / (2 * c2));
  }
  return clamp(-c0 / c1);
}

const random = rng(0x9e3779b9);
const rows = [];
const reused = new Float64Array(100000);
console.log("| keys | handles | valueAt: ours | JS | ratio | sample 100,000: ours | JS loop | ratio | sampleView | JS, reused array | ratio | max difference |");
console.log("| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
for (const n of [10, 100, 1000, 10000, 100000]) {
  for (const bezier of [false, true]) {
    const s = spec(n, bezier, random);
    const track = new core.Track(s);
    const js = plain(s);
    const [a, b] = [track.start, track.end];
    const times = Float64Array.from({ length: 10000 }, () => a + (b - a) * random());
    const count = 100000;
    // The same answers first.
    const ours = track.sample(a, b, count);
    let diff = 0, scale = 0;
    for (let i = 0; i < count; i++) {
      const x = js(a + ((b - a) * i) / (count - 1));
      diff = Math.max(diff, Math.abs(x - ours[i]));
      scale = Math.max(scale, Math.abs(x));
    }
    const view = track.sampleView(a, b, count);
    for (let i = 0; i < count; i++) if (view[i] !== ours[i]) throw new Error(`sampleView differs from sample at ${i}`);
    if (!(diff <= 1e-9 * scale)) throw new Error(`${n} keys, ${bezier ? "bezier" : "monotone"}: JS and ours differ by ${diff}`);
    let sink = 0;
    const row = {
      keys: n,
      handles: bezier ? "free bezier" : "monotone",
      valueAt: {
        ours: median(() => { for (const x of times) sink += track.valueAt(x); }) / times.length * 1e6,
        js: median(() => { for (const x of times) sink += js(x); }) / times.length * 1e6,
      },
      sample: {
        ours: median(() => { sink += track.sample(a, b, count)[7]; }, 31, 10) / count * 1e6,
        js: median(() => {
          const out = new Float64Array(count);
          for (let i = 0; i < count; i++) out[i] = js(a + ((b - a) * i) / (count - 1));
          sink += out[7];
        }, 31, 10) / count * 1e6,
      },
      view: {
        ours: median(() => { sink += track.sampleView(a, b, count)[7]; }, 31, 10) / count * 1e6,
        js: median(() => {
          for (let i = 0; i < count; i++) reused[i] = js(a + ((b - a) * i) / (count - 1));
          sink += reused[7];
        }, 31, 10) / count * 1e6,
      },
      difference: diff / scale,
    };
    track.free();
    if (!Number.isFinite(sink)) throw new Error("unreachable");
    rows.push(row);
    const f = (x) => x.toFixed(1);
    console.log(`| ${n} | ${row.handles} | ${f(row.valueAt.ours)} ns | ${f(row.valueAt.js)} ns | ${(row.valueAt.js / row.valueAt.ours).toFixed(2)}× | ${f(row.sample.ours)} ns | ${f(row.sample.js)} ns | ${(row.sample.js / row.sample.ours).toFixed(2)}× | ${f(row.view.ours)} ns | ${f(row.view.js)} ns | ${(row.view.js / row.view.ours).toFixed(2)}× | ${row.difference.toExponential(1)} |`);
  }
}
writeFileSync(new URL("track.json", import.meta.url), JSON.stringify(rows, null, 1) + "\n");
