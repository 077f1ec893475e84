// Arc length, flattening and Animation through the built package, in Node.
import { test } from "node:test";
import assert from "node:assert/strict";
import core, { wasm } from "./core.mjs";

const { Curve, Animation, sampleEase, easeNames } = core;
const PATH = { kind: "catmull-rom", points: [[0, 0], [100, 60], [220, 40], [300, 160], [180, 260]] };

/** |a − b| ≤ tol, with a message. */
function near(a, b, tol, what) {
  assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (off ${Math.abs(a - b)}, allowed ${tol})`);
}

test("arc length: a polyline's length and its inverse", () => {
  const c = new Curve({ kind: "linear", points: [[0, 0], [30, 40], [30, 100]] });
  assert.ok(Math.abs(c.length() - 110) < 1e-12);
  assert.ok(Math.abs(c.distanceAt(0.5) - 50) < 1e-12);
  assert.ok(Math.abs(c.uAtDistance(80) - 0.75) < 1e-12);
  const p = c.pointAtDistance(80);
  assert.ok(Math.abs(p[0] - 30) < 1e-12 && Math.abs(p[1] - 70) < 1e-12);
  assert.ok(p instanceof Float64Array);
  // In one call: the same points, concatenated.
  const many = c.pointsAtDistances(new Float64Array([0, 50, 80, c.length()]));
  assert.deepEqual([...many.slice(4, 6)], [...p]);
  assert.deepEqual([...many.slice(0, 2)], [0, 0]);
  assert.deepEqual([...many.slice(6)], [30, 100]);
  assert.throws(() => c.pointsAtDistances(new Float64Array([1, NaN])), /^Error: distances\[1\]: must be a finite number/);
  const even = c.sampleEvenly(12);
  assert.equal(even.length, 24);
  for (let k = 1; k < 12; k++) {
    const d = Math.hypot(even[2 * k] - even[2 * k - 2], even[2 * k + 1] - even[2 * k - 1]);
    assert.ok(Math.abs(d - 10) < 1e-9, `spacing ${d}`);
  }
});

test("flatten, flattenTree and flattenTolerance", () => {
  const c = new Curve({ kind: "bezier", points: [[0, 0], [100, 100], [200, -100], [300, 0]] });
  const poly = c.flatten(0.001);
  const tree = c.flattenTree(0.001);
  const stride = 4 + 2 * 2;
  assert.equal(tree.length / stride + 1, poly.length / 2);
  assert.deepEqual([...poly.slice(0, 2)], [0, 0]);
  assert.deepEqual([...poly.slice(-2)], [300, 0]);
  for (let i = 0; i < tree.length; i += stride) assert.ok(tree[i + 3] >= 0 && tree[i + 2] > tree[i + 1]);
  const tol = c.flattenTolerance(0.25);
  assert.deepEqual([...tol.slice(-2)], [300, 0]);
  assert.ok(tol.length / 2 < poly.length / 2 + 100);
  assert.throws(() => c.flatten(0), /epsilon: must be a finite number > 0/);
  assert.throws(() => c.flattenTolerance(1e-12), /tolerance: must be at least/);
});

test("Animation: keyed timing, constant speed, loops, states", () => {
  const a = new Animation({ path: PATH, duration: 4, keyTimes: [0, 0.5, 2, 3, 4] });
  assert.equal(a.duration, 4);
  assert.deepEqual([...a.keyTimes], [0, 0.5, 2, 3, 4]);
  assert.deepEqual([...a.positionAt(2)], [220, 40]);
  const s = a.stateAt(1);
  assert.equal(s.length, 3);
  const c = new Animation({ path: PATH, duration: 2, speed: "constant", loop: "repeat" });
  const v = c.speedAt(0.3);
  assert.ok(Math.abs(v - c.pathLength / 2) < 1e-8 * v);
  const p1 = c.positionAt(0.7), p2 = c.positionAt(0.7 + 2 * 1000);
  assert.ok(Math.hypot(p1[0] - p2[0], p1[1] - p2[1]) < 1e-9);
  assert.ok(Math.abs(c.distanceAt(1) - c.pathLength / 2) < 1e-9 * c.pathLength);
  const frames = c.inbetweens(12);
  assert.equal(frames.length, 24 * 3);
  const states = c.sampleStates(new Float64Array([0, 1, 2]));
  assert.equal(states.length, 9);
  assert.ok(Math.abs(c.easeAt(0.5) - 0.5) < 1e-15);
});

test("Animation: 3D with quaternion keys and channels", () => {
  const a = new Animation({
    path: { kind: "catmull-rom", points: [[0, 0, 0], [1, 2, 0], [3, 1, 1]] },
    duration: 2,
    orient: "path",
    rotations: [[0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2], [0, 0, 1, 0]],
    channels: { scale: [1, 2, 3], colour: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] },
  });
  const s = a.stateAt(0.5);
  assert.equal(s.length, 7);
  assert.ok(Math.abs(Math.hypot(s[3], s[4], s[5], s[6]) - 1) < 1e-12);
  const ch = a.channelsAt(1);
  assert.equal(ch.scale, 2);
  assert.deepEqual([...ch.colour], [0, 1, 0]);
});

test("eases sample from names and objects", () => {
  const names = easeNames();
  assert.ok(names.includes("elastic-in-out") && names.includes("smoothstep") && names.length === 33);
  for (const n of names) {
    const v = sampleEase(n, 11);
    assert.equal(v[0], 0);
    assert.equal(v[10], 1);
  }
  assert.deepEqual([...sampleEase({ steps: 2 }, 5)], [0, 0, 0.5, 0.5, 1]);
  assert.throws(() => sampleEase("wobble", 5), /ease: unknown ease "wobble"/);
});

test("toSvgPath and easeCss", () => {
  const c = new Curve({ kind: "bezier", points: [[0, 0], [10, 20], [30, 20], [40, 0]] });
  assert.equal(c.toSvgPath(), "M0 0 C10 20 30 20 40 0");
  assert.throws(() => new Curve({ kind: "linear", points: [[0, 0, 0], [1, 1, 1]] }).toSvgPath(), /toSvgPath: needs a 2D curve/);
  const a = (ease) => new Animation({ path: PATH, duration: 1, ease }).easeCss();
  assert.equal(a("linear"), "linear");
  assert.equal(a("smoothstep"), "cubic-bezier(0.3333333333333333, 0, 0.6666666666666666, 1)");
  assert.equal(a({ steps: 3 }), "steps(3, jump-end)");
  assert.match(a("elastic-out"), /^linear\(0 0%, .*1 100%\)$/);
});

test("toCssKeyframes, and the .d.ts types the spec objects", async () => {
  const a = new Animation({ path: PATH, duration: 3, loop: "pingpong" });
  const css = a.toCssKeyframes("glide");
  assert.match(css, /^\/\* animation: glide 3s linear infinite alternate; \*\/\n@keyframes glide \{\n  0% \{ transform: translate\(0px, 0px\) rotate\(0rad\); \}/);
  assert.match(css, /\n\}\n$/);
  assert.throws(() => a.toCssKeyframes("</style>"), /^Error: name: must be a CSS name/);
  const { readFileSync } = await import("node:fs");
  const dts = readFileSync(new URL("../../www/pkg/inbetween.d.ts", import.meta.url), "utf8");
  assert.match(dts, /constructor\(spec: CurveSpec\);/);
  assert.match(dts, /constructor\(spec: AnimationSpec\);/);
  assert.match(dts, /export interface AnimationSpec \{/);
  assert.match(dts, /export type Ease =/);
});

test("Animation: stateView and statesView read wasm memory without copying", () => {
  const a = new Animation({ path: PATH, duration: 4, loop: "repeat" });
  const first = a.stateView(1);
  assert.equal(first.buffer, wasm.memory.buffer, "a view of wasm memory, not a copy");
  assert.deepEqual([...first], [...a.stateAt(1)]);
  const offset = first.byteOffset;
  // Per frame: the same buffer every time, and wasm memory does not grow.
  const pages = wasm.memory.buffer.byteLength;
  for (let k = 0; k < 1000; k++) {
    const v = a.stateView(k / 60);
    assert.equal(v.byteOffset, offset);
    assert.deepEqual([...v], [...a.stateAt(k / 60)]);
  }
  assert.equal(wasm.memory.buffer.byteLength, pages);
  const times = new Float64Array([0, 0.5, 1.5, 3.9]);
  assert.deepEqual([...a.statesView(times)], [...a.sampleStates(times)]);
  assert.throws(() => a.statesView(new Float64Array([0, NaN])), /^Error: times\[1\]: must be a finite number/);
  // Growing wasm memory detaches an old view: it is to be read at once.
  const held = a.stateView(2);
  const before = wasm.memory.buffer.byteLength;
  new Curve({ kind: "linear", points: Array.from({ length: 1 << 18 }, (_, i) => [i, i]) }).free();
  assert.ok(wasm.memory.buffer.byteLength > before, "the big curve grew wasm memory");
  assert.equal(held.length, 0, "the old view is detached");
  assert.equal(a.stateView(2).length, 3, "a new call gives a live view");
  a.free();
});

test("a path-oriented 3D animation of 700,000 points builds (its frames are capped, not wasm memory)", () => {
  const points = Array.from({ length: 700000 }, (_, i) => [i, Math.sin(i / 10) * 50, Math.cos(i / 7) * 30]);
  const a = new Animation({ path: { kind: "linear", points }, duration: 10, orient: "path" });
  const s = a.stateAt(5);
  assert.equal(s.length, 7);
  assert.ok([...s].every(Number.isFinite));
  a.free();
});

test("toTracks: the playground's per-key angles and scales as tracks, the same motion", async () => {
  const { readFileSync } = await import("node:fs");
  const scenes = ["loop.json", "wave.json"].map((f) => JSON.parse(readFileSync(new URL(`../../www/scenes/${f}`, import.meta.url))).animation);
  const kinds = ["linear", "hermite", "bezier", "bspline", "catmull-rom", "natural"];
  const base = { path: { kind: "catmull-rom", points: [[170, 300], [330, 120], [560, 170], [800, 110], [780, 440], [480, 480], [300, 420]], closed: true, alpha: 0.5 }, duration: 6, loop: "repeat", orient: "path" };
  const n = 7;
  const angles = Array.from({ length: n }, (_, i) => 2.5 * Math.sin(1.7 * i));
  const scales = Array.from({ length: n }, (_, i) => 1 + 0.4 * Math.cos(i));
  const specs = [...scenes];
  for (const speed of ["keyed", "constant"]) {
    for (const ease of ["linear", "sine-in-out", "back-in-out", "bounce-out", { steps: 6 }]) {
      for (const closed of [true, false]) {
        specs.push({ ...base, path: { ...base.path, closed }, speed, ease, rotations: angles, channels: { scale: scales, tint: angles.map((a) => [a, 2 * a, 0.5]) } });
      }
    }
  }
  for (const kind of kinds.filter((k) => k !== "bezier" && k !== "hermite")) {
    specs.push({ ...base, path: { kind, points: base.path.points, closed: false }, rotations: angles, channels: { scale: scales } });
  }
  const turn = 2 * Math.PI;
  for (const spec of specs) {
    const a = new Animation(spec);
    const b = a.toTracks();
    try {
      const exact = (spec.speed ?? "keyed") === "keyed" && (spec.ease ?? "linear") === "linear";
      const largest = Math.max(1, ...(spec.rotations ?? []).map(Math.abs), ...Object.values(spec.channels ?? {}).flat(2).map(Math.abs));
      const bound = exact ? 1e-12 * largest : 1e-6 * largest;
      const what = `${spec.path.kind} ${spec.path.closed ? "closed" : "open"}, ${spec.speed ?? "keyed"}, ${JSON.stringify(spec.ease ?? "linear")}`;
      for (let k = 0; k <= 3000; k++) {
        const t = (2 * spec.duration * k) / 3000 + 1e-7 * (k % 3);
        const [x, y] = [a.stateAt(t), b.stateAt(t)];
        near(x[0], y[0], 1e-9, `${what}: x at ${t}`);
        near(x[1], y[1], 1e-9, `${what}: y at ${t}`);
        const da = x[2] - y[2];
        near(da - Math.round(da / turn) * turn, 0, bound, `${what}: the angle at ${t} (up to whole turns)`);
        const [ca, cb] = [a.channelsAt(t), b.channelsAt(t)];
        assert.deepEqual(Object.keys(cb), Object.keys(ca));
        for (const name of Object.keys(ca)) {
          const [p, q] = [ca[name], cb[name]].map((v) => (typeof v === "number" ? [v] : [...v]));
          p.forEach((v, j) => near(v, q[j], bound, `${what}: ${name}[${j}] at ${t}`));
        }
      }
    } finally {
      a.free();
      b.free();
    }
  }
});

test("review 25: the timing track of keyed speed (trackData) stays within 1e-4 of the path's length, for eases that wiggle, bounce and overshoot", () => {
  for (const ease of ["elastic-out", "elastic-in-out", "bounce-out", "back-out"]) {
    for (const n of [2, 6]) {
      const path = { kind: "catmull-rom", points: Array.from({ length: n }, (_, i) => [100 * i, i % 2 ? 50 : 0]) };
      const a = new core.Animation({ path, duration: 3, ease });
      const b = new core.Animation({ path, duration: 3, timing: a.trackData("timing") });
      let worst = 0;
      for (let i = 0; i <= 12000; i++) {
        const t = (3 * i) / 12000;
        const [p, q] = [a.positionAt(t), b.positionAt(t)];
        worst = Math.max(worst, Math.hypot(p[0] - q[0], p[1] - q[1]) / a.pathLength);
      }
      assert.ok(worst <= 1e-4, `${ease}, ${n} keys: ${worst}`);
      a.free();
      b.free();
    }
  }
});
