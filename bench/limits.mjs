// Each bulk call of the JS API at its limit: its time and the memory it takes.
// `node bench/limits.mjs` after ./scripts/build.sh (a few minutes); `node bench/limits.mjs
// <case>` measures one. Each case runs in a process of its own, on a fresh wasm instance:
// "wasm memory" is how much the call grew wasm memory beyond what its object already held
// (wasm memory never shrinks, so this is the call's peak), "out" the size of what it returns.
// Time: the first call, the slowest (it grows wasm memory, and fills any lazy table).
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";

/** A wobbly 3D path of `n` keys (2D: `z` dropped), deterministic. */
function keys(n, dim = 3) {
  return Array.from({ length: n }, (_, i) => {
    const a = i * 0.7;
    const p = [i * 10 + 30 * Math.sin(a), 200 * Math.cos(a * 0.31) + 20 * Math.sin(a * 3), 50 * Math.sin(a * 0.13)];
    return p.slice(0, dim);
  });
}

/** `n` points swinging across a 200-unit square. */
const zigzag = (n) => Array.from({ length: n }, (_, i) => [100 * Math.sin(i * 0.7), 100 * Math.cos(i * 1.3)]);

const M = 1_000_000; // the most points a spec may have (the spec reader's MAX_POINTS)
const quats = (n) => {
  const q = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const a = i * 0.01;
    q.set([0, Math.sin(a / 2), 0, Math.cos(a / 2)], 4 * i);
  }
  return q;
};
const ramp = (n, top) => Float64Array.from({ length: n }, (_, i) => (i * top) / n);

/** [name, limit as the README states it, setup(core) → the object, call(object)] */
const CASES = [
  ["new Curve", "1,000,000 3D points", (core) => ({ kind: "catmull-rom", points: keys(M) }), (spec, core) => new core.Curve(spec)],
  ["new Animation", "1,000,000 3D points, constant speed", () => ({ path: { kind: "catmull-rom", points: keys(M) }, duration: 10, speed: "constant" }), (spec, core) => new core.Animation(spec)],
  // 3D path orientation keeps 32 rotation-minimizing frames a segment: at 1,000,000 points
  // that needs more than wasm32's 4 GiB, and the allocation failure traps (see README).
  ["new Animation (3D, orient path)", "100,000 3D points, path orientation", () => ({ path: { kind: "catmull-rom", points: keys(M / 10) }, duration: 10, orient: "path" }), (spec, core) => new core.Animation(spec)],
  ["sample", "2^22 points, 3D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(1000) }), (c) => c.sample(1 << 22)],
  ["sampleEvenly", "2^22 points, 3D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(1000) }), (c) => c.sampleEvenly(1 << 22)],
  ["curvatureComb", "2^21 teeth, 3D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(1000) }), (c) => c.curvatureComb(1 << 21)],
  ["pointsAtDistances", "2^22 distances, 3D", (core) => { const c = new core.Curve({ kind: "catmull-rom", points: keys(1000) }); return [c, ramp(1 << 22, c.length())]; }, ([c, d]) => c.pointsAtDistances(d)],
  ["flatten", "2^20 points (epsilon too small: the error)", (core) => new core.Curve({ kind: "bezier", points: keys(4) }), (c) => { try { return c.flatten(5e-324); } catch (e) { return e; } }],
  ["flattenTree", "2^20 leaves, 3D", (core) => new core.Curve({ kind: "bezier", points: keys(4) }), (c) => c.flattenTree(1e-12)],
  ["flattenTolerance", "1,021,467 of 2^20 points, 3D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(1000) }), (c) => c.flattenTolerance(3e-6)],
  ["nearest", "a curve of 1,000,000 points", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M) }), (c) => c.nearest([5000, 20, 0])],
  ["continuity", "1,000,000 points (999,998 joints)", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M) }), (c) => c.continuity()],
  ["toBezier", "1,000,000 points, 3D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M) }), (c) => c.toBezier()],
  ["toSvgPath", "1,000,000 points, 2D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M, 2) }), (c) => c.toSvgPath()],
  ["sampleStates", "2^21 times, 3D", (core) => [new core.Animation({ path: { kind: "catmull-rom", points: keys(1000) }, duration: 10, orient: "path" }), ramp(1 << 21, 10)], ([a, t]) => a.sampleStates(t)],
  ["statesView", "2^16 times, 3D", (core) => [new core.Animation({ path: { kind: "catmull-rom", points: keys(1000) }, duration: 10, orient: "path" }), ramp(1 << 16, 10)], ([a, t]) => a.statesView(t)],
  ["inbetweens", "2^20 frames, 3D", (core) => new core.Animation({ path: { kind: "catmull-rom", points: keys(1000) }, duration: (1 << 20) / 60, orient: "path" }), (a) => a.inbetweens(60)],
  // A tight zigzag, so that the halving goes to its full depth (2^18 keyframes) everywhere.
  ["toCssKeyframes", "1,000,000 2D points in a 200-unit square, path orientation", (core) => new core.Animation({ path: { kind: "catmull-rom", points: zigzag(M) }, duration: 10, orient: "path" }), (a) => a.toCssKeyframes("glide")],
  ["toGltf", "1,000,000 3D points", (core) => new core.Animation({ path: { kind: "catmull-rom", points: keys(M) }, duration: 10 }), (a) => a.toGltf()],
  ["sampleEase", "2^24 values", () => ({ cubicBezier: [0.3, 0, 0.6, 1] }), (e, core) => core.sampleEase(e, 1 << 24)],
  ["interpolateQuaternions", "2^16 keys, squad", () => quats(1 << 16), (q, core) => core.interpolateQuaternions(q, false, "squad", 0.37)],
];

/** Bytes of what a call returned. */
function size(r) {
  if (r instanceof Error) return 0;
  if (ArrayBuffer.isView(r)) return r.byteLength;
  if (typeof r === "string") return 2 * r.length;
  if (Array.isArray(r)) return r.length * 5 * 8; // continuity: 5 numbers a joint (objects are more)
  return 0;
}

async function measure(name) {
  const { readFileSync } = await import("node:fs");
  const core = await import("../www/pkg/inbetween.js");
  const wasm = core.initSync({ module: readFileSync(new URL("../www/pkg/inbetween_bg.wasm", import.meta.url)) });
  const [, , setup, call] = CASES.find(([n]) => n === name);
  const object = setup(core);
  const before = wasm.memory.buffer.byteLength;
  const times = [];
  let out = 0;
  for (let k = 0; k < 3; k++) {
    const start = performance.now();
    const r = call(object, core);
    times.push(performance.now() - start);
    out = size(r);
    if (r && typeof r.free === "function") r.free();
    if (k === 0 && times[0] > 20_000) break; // slow enough: once is the figure
  }
  return { ms: times[0], grew: wasm.memory.buffer.byteLength - before, held: before, out };
}

const mib = (n) => (n >= 2 ** 20 ? `${(n / 2 ** 20).toFixed(1)} MiB` : `${(n / 1024).toFixed(0)} KiB`);
const ms = (t) => (t >= 1000 ? `${(t / 1000).toFixed(2)} s` : `${t.toFixed(t < 10 ? 2 : 0)} ms`);

if (process.argv[2]) {
  console.log(JSON.stringify(await measure(process.argv[2])));
} else {
  console.log("| call | at its limit | time | wasm memory | out |");
  console.log("| --- | --- | --- | --- | --- |");
  for (const [name, limit] of CASES) {
    const json = execFileSync(process.execPath, ["--max-old-space-size=4096", fileURLToPath(import.meta.url), name], { encoding: "utf8" });
    const r = JSON.parse(json);
    console.log(`| \`${name}\` | ${limit} | ${ms(r.ms)} | ${mib(r.grew)} (object ${mib(r.held)}) | ${r.out ? mib(r.out) : "—"} |`);
  }
}
