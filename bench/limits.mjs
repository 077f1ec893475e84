// Each bulk call of the JS API at its limit: its time and the memory it takes.
// `node bench/limits.mjs` after ./scripts/build.sh (a few minutes); `node bench/limits.mjs
// <case> [runs]` measures one. tests/js/limits.test.mjs runs each case once and asserts
// that it answers, within its memory bound. Each case runs in a process of its own, on a fresh wasm instance:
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

/** A 2D track of `n` Bézier keys (auto handles), one a second, for the Track cases. */
const trackKeys = (n, dim = 1) => ({ keys: Array.from({ length: n }, (_, i) => ({ time: i, value: dim === 1 ? Math.sin(i * 0.7) * 10 : [Math.sin(i * 0.7), Math.cos(i)] })) });
const MAX_KEYS = 1 << 17; // the most keys a track may have (src/track.rs MAX_KEYS)
const curve3 = (core, n = 1000) => new core.Curve({ kind: "catmull-rom", points: keys(n) });
const MiB = 2 ** 20;

/**
 * [name, limit as the README states it, setup(core) → the object, call(object), bound]:
 * `bound` is the most wasm memory the call may grow by, in bytes (`--check` asserts it, with
 * no trap: the README's Limits table states these).
 */
export const CASES = [
  ["new Curve", "1,000,000 3D points", () => ({ kind: "catmull-rom", points: keys(M) }), (spec, core) => new core.Curve(spec), 384 * MiB],
  ["new Animation", "1,000,000 3D points, constant speed", () => ({ path: { kind: "catmull-rom", points: keys(M) }, duration: 10, speed: "constant" }), (spec, core) => new core.Animation(spec), 384 * MiB],
  // 3D path orientation keeps at most 2^21 rotation-minimizing frames (src/animation.rs).
  ["new Animation (3D, orient path)", "1,000,000 3D points, path orientation", () => ({ path: { kind: "catmull-rom", points: keys(M) }, duration: 10, orient: "path" }), (spec, core) => new core.Animation(spec), 1024 * MiB],
  ["sample", "2^22 points, 3D", (core) => curve3(core), (c) => c.sample(1 << 22), 128 * MiB],
  ["sampleEvenly", "2^22 points, 3D", (core) => curve3(core), (c) => c.sampleEvenly(1 << 22), 128 * MiB],
  ["curvatureComb", "2^21 teeth, 3D", (core) => curve3(core), (c) => c.curvatureComb(1 << 21), 128 * MiB],
  ["pointsAtDistances", "2^22 distances, 3D", (core) => { const c = curve3(core); return [c, ramp(1 << 22, c.length())]; }, ([c, d]) => c.pointsAtDistances(d), 160 * MiB],
  ["flatten", "2^20 points (epsilon too small: the error)", (core) => new core.Curve({ kind: "bezier", points: keys(4) }), (c) => { try { return c.flatten(5e-324); } catch (e) { return e; } }, 192 * MiB],
  ["flattenTree", "2^20 leaves, 3D", (core) => new core.Curve({ kind: "bezier", points: keys(4) }), (c) => c.flattenTree(1e-12), 192 * MiB],
  ["flattenTolerance", "1,021,467 of 2^20 points, 3D", (core) => curve3(core), (c) => c.flattenTolerance(3e-6), 64 * MiB],
  ["nearest", "a curve of 1,000,000 points", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M) }), (c) => c.nearest([5000, 20, 0]), 1 * MiB],
  ["continuity", "1,000,000 points (999,998 joints)", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M) }), (c) => c.continuity(), 1 * MiB],
  ["toBezier", "1,000,000 points, 3D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M) }), (c) => c.toBezier(), 96 * MiB],
  ["toSvgPath", "1,000,000 points, 2D", (core) => new core.Curve({ kind: "catmull-rom", points: keys(M, 2) }), (c) => c.toSvgPath(), 448 * MiB],
  ["sampleStates", "2^21 times, 3D", (core) => [new core.Animation({ path: { kind: "catmull-rom", points: keys(1000) }, duration: 10, orient: "path" }), ramp(1 << 21, 10)], ([a, t]) => a.sampleStates(t), 160 * MiB],
  ["statesView", "2^16 times, 3D", (core) => [new core.Animation({ path: { kind: "catmull-rom", points: keys(1000) }, duration: 10, orient: "path" }), ramp(1 << 16, 10)], ([a, t]) => a.statesView(t), 8 * MiB],
  ["inbetweens", "2^20 frames, 3D", (core) => new core.Animation({ path: { kind: "catmull-rom", points: keys(1000) }, duration: (1 << 20) / 60, orient: "path" }), (a) => a.inbetweens(60), 96 * MiB],
  // A tight zigzag, so that the halving goes to its full depth (2^18 keyframes) everywhere.
  ["toCssKeyframes", "1,000,000 2D points in a 200-unit square, path orientation", (core) => new core.Animation({ path: { kind: "catmull-rom", points: zigzag(M) }, duration: 10, orient: "path" }), (a) => a.toCssKeyframes("glide"), 256 * MiB],
  ["toWebAnimation", "1,000,000 2D points in a 200-unit square, path orientation", (core) => new core.Animation({ path: { kind: "catmull-rom", points: zigzag(M) }, duration: 10, orient: "path" }), (a) => a.toWebAnimation(), 256 * MiB],
  ["toGltf", "1,000,000 3D points", (core) => new core.Animation({ path: { kind: "catmull-rom", points: keys(M) }, duration: 10 }), (a) => a.toGltf(), 768 * MiB],
  // Sampled translation (2^18 times at most) and rotation (2^20 samples at most).
  ["toGltf (3D, orient path)", "1,000,000 3D points, constant speed, path orientation", (core) => new core.Animation({ path: { kind: "catmull-rom", points: keys(M) }, duration: 10, speed: "constant", orient: "path" }), (a) => a.toGltf(), 256 * MiB],
  // A key at each joint: a path of 2^17 points, the most whose tracks a spec can read back.
  ["toTracks", "2^17 2D points with a channel and key angles", (core) => new core.Animation({ path: { kind: "catmull-rom", points: zigzag(MAX_KEYS) }, duration: 10, rotations: ramp(MAX_KEYS, 6), channels: { opacity: ramp(MAX_KEYS, 1) } }), (a) => a.toTracks(), 320 * MiB],
  ["sampleEase", "2^24 values", () => ({ cubicBezier: [0.3, 0, 0.6, 1] }), (e, core) => core.sampleEase(e, 1 << 24), 160 * MiB],
  ["interpolateQuaternions", "2^16 keys, squad", () => quats(1 << 16), (q, core) => core.interpolateQuaternions(q, false, "squad", 0.37), 16 * MiB],
  ["new Track", "2^17 keys", () => trackKeys(MAX_KEYS), (spec, core) => new core.Track(spec), 96 * MiB],
  ["Track.sample", "2^22 values, 2 components", (core) => new core.Track(trackKeys(MAX_KEYS, 2)), (t) => t.sample(0, MAX_KEYS, 1 << 22), 96 * MiB],
  ["Track.sampleView", "7·2^16 numbers", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.sampleView(0, MAX_KEYS, 7 << 16), 8 * MiB],
  ["Track.resolvedKeys", "2^17 keys", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.resolvedKeys(), 32 * MiB],
  ["Track.toBezier", "2^17 keys", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.toBezier(), 32 * MiB],
  ["Track.overshoot", "2^17 keys", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.overshoot(), 16 * MiB],
  ["Track.continuity", "2^17 keys", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.continuity(), 16 * MiB],
  ["Track.toCssKeyframes", "2^17 keys", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.toCssKeyframes("k", "opacity"), 160 * MiB],
  ["Track.toWebAnimation", "2^17 keys", (core) => new core.Track(trackKeys(MAX_KEYS)), (t) => t.toWebAnimation("opacity"), 96 * MiB],
  ["trackData", "a channel of 2^17 keys", (core) => new core.Animation({ path: { kind: "linear", points: [[0, 0], [1, 1]] }, duration: MAX_KEYS, channels: { opacity: trackKeys(MAX_KEYS) } }), (a) => a.trackData("opacity"), 1 * MiB],
];

/** Bytes of what a call returned. */
function size(r) {
  if (r instanceof Error) return 0;
  if (ArrayBuffer.isView(r)) return r.byteLength;
  if (typeof r === "string") return 2 * r.length;
  if (Array.isArray(r)) return r.length * 5 * 8; // continuity: 5 numbers a joint (objects are more)
  return 0;
}

/** Measure case `name`, the best of `runs` calls (one if the first takes 20 s). */
async function measure(name, runs) {
  const { readFileSync } = await import("node:fs");
  const core = await import("../www/pkg/inbetween.js");
  const wasm = core.initSync({ module: readFileSync(new URL("../www/pkg/inbetween_bg.wasm", import.meta.url)) });
  const [, , setup, call] = CASES.find(([n]) => n === name);
  const object = setup(core);
  const before = wasm.memory.buffer.byteLength;
  const times = [];
  let out = 0;
  for (let k = 0; k < runs; k++) {
    const start = performance.now();
    const r = call(object, core);
    times.push(performance.now() - start);
    out = size(r);
    if (r && typeof r.free === "function") r.free();
    if (k === 0 && times[0] > 20_000) break; // slow enough: once is the figure
  }
  return { ms: times[0], grew: wasm.memory.buffer.byteLength - before, held: before, out };
}

/**
 * Run case `name` in a process of its own (a fresh wasm instance): its measure, or
 * `{ error }` when the call threw or the process died (a trap, or out of memory).
 */
export function run(name, runs = 3) {
  try {
    const args = ["--max-old-space-size=4096", fileURLToPath(import.meta.url), name, String(runs)];
    return JSON.parse(execFileSync(process.execPath, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] }));
  } catch (e) {
    return { error: String(e.stderr || e.message).split("\n").filter((l) => /Error/.test(l)).slice(0, 2).join(" ") || String(e.message) };
  }
}

export const mib = (n) => (n >= 2 ** 20 ? `${(n / 2 ** 20).toFixed(1)} MiB` : `${(n / 1024).toFixed(0)} KiB`);
const ms = (t) => (t >= 1000 ? `${(t / 1000).toFixed(2)} s` : `${t.toFixed(t < 10 ? 2 : 0)} ms`);

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  if (process.argv[2]) {
    console.log(JSON.stringify(await measure(process.argv[2], Number(process.argv[3] ?? 3))));
  } else {
    console.log("| call | at its limit | time | wasm memory | bound | out |");
    console.log("| --- | --- | --- | --- | --- | --- |");
    for (const [name, limit, , , bound] of CASES) {
      const r = run(name);
      const memory = r.error ? `failed: ${r.error}` : `${mib(r.grew)} (object ${mib(r.held)})`;
      console.log(`| \`${name}\` | ${limit} | ${r.error ? "—" : ms(r.ms)} | ${memory} | ${mib(bound)} | ${r.out ? mib(r.out) : "—"} |`);
    }
  }
}
