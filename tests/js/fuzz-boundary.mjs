// A fuzz of the JS boundary: random JS values of every kind into every export, method,
// getter and constructor of the package (found from its exports and their prototypes, so a
// new export is fuzzed without being listed here). Each call must give either an Error whose
// message starts with an argument's or a field's name and a colon, or an answer of the
// right shape with finite numbers; never a trap (RuntimeError), a TypeError or anything
// else; wasm memory must stop growing once warmed up; and the module must keep working.
//
// Plain JS, no Node APIs: tests/js/fuzz-boundary.test.mjs runs it in Node and, a slice of
// it, in headless Chromium.

/** A small fast seeded generator (mulberry32): floats in [0, 1). */
function generator(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The names an error message may start with: arguments, spec fields, ease fields. */
const NAMES = new Set([
  "spec", "path", "kind", "points", "closed", "tangents", "alpha", "tension", "clamped",
  "duration", "keyTimes", "speed", "ease", "loop", "orient", "rotations", "channels",
  "u", "t", "s", "tau", "order", "count", "epsilon", "tolerance", "distances", "point",
  "times", "fps", "name", "keys", "mode", "q", "toSvgPath", "this",
  "t0", "t1", "interpolation", "handles", "before", "after", "joint", "timing", "property",
  "segment", "animation", "task",
]);

const KINDS = ["linear", "hermite", "bezier", "bspline", "catmull-rom", "natural"];
const EASES = ["linear", "sine", "smoothstep", "quad-in", "cubic-out", "back-in-out", "elastic-out", "bounce-in", "expo-in-out"];
const TYPED = [Float64Array, Float32Array, Int8Array, Uint8Array, Uint8ClampedArray, Int16Array, Uint16Array, Int32Array, Uint32Array, BigInt64Array, BigUint64Array];
if (typeof globalThis.Float16Array === "function") TYPED.push(globalThis.Float16Array);
const NUMBERS = [0, -0, 0.5, 1, -1, 2, 3, 0.25, 1.5, -0.5, 7, 100, NaN, Infinity, -Infinity, 1e308, -1e308, 5e-324, 1e-300, 1e100,
  2 ** 53, 2 ** 32, 2 ** 31, 2 ** 22 + 1, 2 ** 24 + 1, 2 ** 40, 1e9, -1e9, 2.5, 1e-9, Number.MAX_VALUE, Number.EPSILON];
const STRINGS = ["", "0.5", "12", "1e3", " 1 ", "true", "linear", "bezier", "slerp", "squad", "naive", "glide", "a\ud800b", "😀", "x".repeat(2000), "NaN", "[object Object]"];

/** Short text for a value, for a failure report (never runs a getter). */
function describe(v, depth = 0) {
  const type = typeof v;
  if (type === "string") return JSON.stringify(v.length > 20 ? v.slice(0, 20) + "…" : v);
  if (type === "bigint") return `${v}n`;
  if (type === "symbol" || type === "function") return type;
  if (type !== "object" || v === null) return String(v);
  if (depth > 2) return "…";
  try {
    if (ArrayBuffer.isView(v)) {
      const name = Object.prototype.toString.call(v).slice(8, -1);
      if (v instanceof DataView || v.byteLength === 0) return `${name}(${v.byteLength})`;
      return `${name}[${Array.from(v.subarray(0, 6), (x) => describe(x)).join(", ")}${v.length > 6 ? `, … (${v.length})` : ""}]`;
    }
    if (Array.isArray(v)) {
      const own = Object.getOwnPropertyDescriptors(v);
      const items = [];
      for (let i = 0; i < Math.min(v.length, 6); i++) {
        const d = own[i];
        items.push(!d ? "<hole>" : d.get ? "<getter>" : describe(d.value, depth + 1));
      }
      return `[${items.join(", ")}${v.length > 6 ? `, … (${v.length})` : ""}]`;
    }
    const own = Object.getOwnPropertyDescriptors(v);
    return `{${Object.entries(own).slice(0, 8).map(([k, d]) => `${k}: ${d.get ? "<getter>" : describe(d.value, depth + 1)}`).join(", ")}}`;
  } catch {
    return "<proxy>";
  }
}

/**
 * Run `cases` random calls against the package `core`, whose wasm memory is `wasmMemory`.
 * Returns the counts, wasm memory's size before, after the warm-up (the first `warmup` of the
 * cases) and at the end, and the first failures.
 */
export function fuzz({ core, wasmMemory, cases = 3000, seed = 1, warmup = 0.25, maxFailures = 10, slack = 2 * 65536 }) {
  const memory = () => wasmMemory.buffer.byteLength;
  const random = generator(seed);
  const int = (n) => Math.floor(random() * n);
  const pick = (list) => list[int(list.length)];
  const chance = (p) => random() < p;

  const { Curve, Animation, Track } = core;
  const BIG = Array.from({ length: 1 << 14 }, (_, i) => [i, (i * 7) % 13]);
  const failures = [];
  const stats = { cases: 0, errors: 0, answers: 0, checked: 0, getters: 0, calls: {} };

  // --- The things to call, found from the package itself. ---
  const classes = Object.entries(core).filter(([, v]) => typeof v === "function" && v.prototype && typeof v.prototype.free === "function");
  const functions = Object.entries(core).filter(([k, v]) => typeof v === "function" && !classes.some(([c]) => c === k) && !["default", "initSync"].includes(k) && !k.startsWith("__"));
  const targets = [];
  for (const [name, fn] of functions) targets.push({ name, call: (args) => fn(...args), arity: fn.length });
  for (const [cls, C] of classes) {
    targets.push({ name: `new ${cls}`, cls, construct: C, arity: 1 });
    for (const key of Object.getOwnPropertyNames(C.prototype)) {
      if (["constructor", "free", "__destroy_into_raw"].includes(key)) continue;
      const d = Object.getOwnPropertyDescriptor(C.prototype, key);
      if (d.get) targets.push({ name: `${cls}.${key}`, cls, getter: d.get, arity: 0 });
      else if (typeof d.value === "function") targets.push({ name: `${cls}.${key}`, cls, method: d.value, arity: d.value.length });
    }
  }

  // --- Receivers: long-lived fixtures, and fresh ones for calls that may free theirs. ---
  const curveSpecs = [
    { kind: "catmull-rom", points: [[0, 0], [100, 50], [200, 0], [300, 80]] },
    { kind: "bezier", points: [[0, 0, 0], [10, 20, 5], [30, 20, -5], [40, 0, 0]] },
    { kind: "natural", points: [[0, 0], [50, 80], [100, 0], [150, 40]], closed: true },
    { kind: "bspline", points: [[0, 0], [10, 30], [40, 30], [50, 0], [80, 10]], clamped: false },
  ];
  const animationSpecs = [
    { path: curveSpecs[0], duration: 2, loop: "repeat", orient: "path", channels: { scale: [1, 2, 1, 3] } },
    { path: { kind: "linear", points: [[0, 0, 0], [10, 0, 0], [10, 10, 5]] }, duration: 3, speed: "constant", rotations: [[0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2], [0, 0, 1, 0]], ease: "sine" },
    { path: curveSpecs[2], duration: 1.5, loop: "pingpong", ease: { cubicBezier: [0.3, 0, 0.6, 1] } },
    { path: curveSpecs[0], duration: 2, loop: "repeat", orient: "path", timing: { keys: [{ time: 0, value: 0 }, { time: 1.2, value: 0.9, handles: "monotone" }, { time: 2, value: 1 }] },
      rotations: { keys: [{ time: 0, value: 0 }, { time: 2, value: 3 }] }, channels: { opacity: { keys: [{ time: 0.5, value: [0, 1] }, { time: 1, value: [1, 0], interpolation: "hold" }], after: "mirror" } } },
  ];
  const trackSpecs = [
    { keys: [{ time: 0, value: 0 }, { time: 1, value: 10, handles: "monotone" }, { time: 3, value: 4, interpolation: "hold" }, { time: 4, value: 4 }], after: "cycle" },
    { keys: [{ time: 0, value: [0, 1] }, { time: 2, value: [3, -1], interpolation: "back-out" }, { time: 2.5, value: [1, 1], handles: "tcb", tension: 0.5 }], before: "mirror", after: "linear" },
    { keys: [{ time: -1, value: [1, 2, 3, 4], handles: "free", in: [-1, [0, 0, 0, 0]], out: [2, [5, 0, 0, 1]] }, { time: 1, value: [0, 0, 0, 0] }], after: "cycle-offset" },
  ];
  const specs = { Animation: animationSpecs, Curve: curveSpecs, Track: trackSpecs };
  const make = (cls, i) => new core[cls](specs[cls][i % specs[cls].length]);
  const fixtures = {};
  const dead = {};
  for (const [cls] of classes) {
    fixtures[cls] = [0, 1, 2, 3].map((i) => make(cls, i));
    dead[cls] = make(cls, 0);
    dead[cls].free();
  }
  // Forged receivers: another class's live object dressed in this class's prototype, and bare
  // objects of this prototype carrying a live pointer, another class's or this class's own.
  const forged = {};
  const dressed = [];
  for (const [cls] of classes) {
    const proto = core[cls].prototype;
    const others = classes.map(([c]) => c).filter((c) => c !== cls);
    forged[cls] = [fixtures[cls][0], ...others.map((o) => fixtures[o][0])].map((f) => Object.assign(Object.create(proto), { __wbg_ptr: f.__wbg_ptr }));
    for (const o of others) {
      const d = make(o, 0);
      dressed.push([o, d]);
      forged[cls].push(Object.setPrototypeOf(d, proto));
    }
  }

  /** The call under way: its receiver, for getters that free it or call into it. */
  const ctx = { receiver: null, hostile: false };

  // --- Values. ---
  function hostileGetter() {
    ctx.hostile = true;
    const what = int(8);
    let reads = 0;
    return function () {
      stats.getters++;
      switch (what) {
        case 0: throw new Error("boom");
        case 1: throw pick([42, Symbol("s"), { toString() { throw new Error("again"); } }, null]);
        case 2: new Curve({ kind: "linear", points: BIG }).free(); return 1; // grows memory once
        case 3: ctx.receiver?.free(); return 0.5;
        case 4: return reads++ === 0 ? 1 : "1";
        case 5: { const r = ctx.receiver; if (r instanceof Animation) r.statesView([0, 0.5]); else if (r instanceof Curve) r.pointAt(0.5); else if (r) r.valueAt(0.5); return 0.25; }
        case 6: { const c = new Curve(curveSpecs[int(curveSpecs.length)]); c.free(); return 2; }
        default: if (Array.isArray(this)) this.length = pick([0, 1, 2 ** 27]); return 3;
      }
    };
  }

  function numbersArray(len = int(9)) {
    return Array.from({ length: len }, () => (random() * 400) - 100);
  }

  function typedArray() {
    const T = pick(TYPED);
    const len = int(9);
    const big = T === BigInt64Array || T === BigUint64Array;
    switch (int(6)) {
      case 0: { const a = new T(len); const b = a.buffer; structuredClone(b, { transfer: [b] }); return a; } // detached
      case 1: { const b = new ArrayBuffer(len * T.BYTES_PER_ELEMENT, { maxByteLength: 64 * T.BYTES_PER_ELEMENT }); const a = new T(b); b.resize(int(len + 1) * T.BYTES_PER_ELEMENT); return a; }
      case 2: return typeof SharedArrayBuffer === "function" ? new T(new SharedArrayBuffer(len * T.BYTES_PER_ELEMENT)) : new T(len);
      case 3: { const a = new T(len); if (len) a[int(len)] = big ? 1n : pick([NaN, Infinity, 1e308, -0]); return a; }
      case 4: { const a = new T(len); Object.defineProperty(a, "length", { get: hostileGetter() }); return a; }
      default: return big ? new T(len) : T.from(numbersArray(len));
    }
  }

  function hostileArray() {
    const a = numbersArray(1 + int(8));
    switch (int(7)) {
      case 0:
      case 1:
      case 2: Object.defineProperty(a, int(a.length), { get: hostileGetter(), enumerable: true, configurable: true }); return a;
      case 3: { const b = []; b.length = pick([2 ** 32 - 1, 2 ** 28, 2 ** 24 + 1]); return b; }
      case 4: return Object.assign([], { length: pick([2 ** 28, 5]) });
      case 5: {
        const trap = hostileGetter();
        return new Proxy(a, {
          get(target, key, receiver) {
            if (key === "length") return pick([target.length, -1, 1.5, "3", 2 ** 40, undefined, { valueOf() { return 2; } }]);
            if (chance(0.2)) return trap.call(target);
            return Reflect.get(target, key, receiver);
          },
          getPrototypeOf() { throw new Error("proto trap"); },
          ownKeys() { return chance(0.5) ? Reflect.ownKeys(a) : ["0", "1", "length"]; },
        });
      }
      default: { const r = Proxy.revocable([1, 2], {}); r.revoke(); return r.proxy; }
    }
  }

  function object() {
    switch (int(7)) {
      case 0: return {};
      case 1: return { length: pick([-1, 2, 2 ** 28, "2"]), 0: 1, 1: 2 };
      case 2: return { valueOf() { return 0.5; }, toString() { return "0.5"; } };
      case 3: return { [Symbol.toPrimitive]() { throw new Error("prim"); } };
      case 4: return new Number(0.5);
      case 5: return new String("linear");
      default: { const o = { x: 1 }; Object.defineProperty(o, "y", { get: hostileGetter(), enumerable: true }); return o; }
    }
  }

  function value(depth = 0) {
    const r = random();
    if (r < 0.1) return pick([undefined, null, true, false]);
    if (r < 0.25) return pick(NUMBERS);
    if (r < 0.3) return random() * 2 - 0.5;
    if (r < 0.33) return pick([0n, 1n, -1n, 2n ** 64n, 2n ** 70n]);
    if (r < 0.35) return Symbol("v");
    if (r < 0.43) return pick(STRINGS);
    if (r < 0.45) return pick([() => 1, function named() {}, class K {}, Math.max]);
    if (r < 0.55) {
      const a = numbersArray();
      if (a.length && chance(0.3)) a[int(a.length)] = pick([NaN, Infinity, "1", null, undefined, 1n, [1]]);
      if (a.length > 2 && chance(0.2)) delete a[1]; // a hole
      return a;
    }
    if (r < 0.6) return Array.from({ length: int(6) }, () => numbersArray(pick([2, 2, 3, 1, 4])));
    if (r < 0.7) return typedArray();
    if (r < 0.76) return object();
    if (r < 0.88) return hostileArray();
    if (r < 0.9) return pick([new DataView(new ArrayBuffer(16)), new ArrayBuffer(8), new Date(0), /re/, new Map(), Promise.resolve(1)]);
    if (depth < 3) return Array.from({ length: int(5) }, () => value(depth + 1));
    return [];
  }

  /** `a` (an array or a typed array) with a hostile getter at one of its indices. */
  function withGetter(a) {
    if (!a.length) return a;
    const inner = Array.isArray(a) ? a : Array.from(a);
    const i = int(inner.length);
    const x = inner[i];
    const trap = hostileGetter();
    Object.defineProperty(inner, i, { get() { const y = trap.call(inner); return typeof y === "number" && typeof x === "number" ? x : y; }, enumerable: true, configurable: true });
    return inner;
  }

  // --- Arguments shaped for each call, mostly valid, often not; arrays often hostile. ---
  const mostly = (p, good) => (chance(p) ? good() : value());
  const hostile = (p, good) => () => (chance(p) ? withGetter(good()) : good());
  const u = () => mostly(0.6, () => random() * 1.6 - 0.3);
  const small = () => mostly(0.6, () => 2 + int(40));
  const positive = () => mostly(0.6, () => pick([0.5, 0.1, 0.01, 1, 2]));
  const numbers = () => mostly(0.6, hostile(0.5, () => (chance(0.5) ? numbersArray(int(17)) : Float64Array.from(numbersArray(int(17))))));
  const point = () => mostly(0.6, hostile(0.5, () => numbersArray(pick([2, 3]))));
  const quats = () => mostly(0.7, hostile(0.5, () => {
    const n = 2 + int(4);
    const k = [];
    for (let i = 0; i < n; i++) {
      const a = random() * 6, s = Math.sin(a / 2);
      k.push(0, 0, s, Math.cos(a / 2));
    }
    return chance(0.5) ? Float64Array.from(k) : k;
  }));
  const ease = () => mostly(0.6, () => pick([...EASES, { steps: 1 + int(5) }, { cubicBezier: [0.2, 0, 0.8, 1] }, { accelerate: 0.3, decelerate: 0.3 }, { sineCruise: [0.2, 0.8] }, { spring: { stiffness: 170, damping: 8 } }, { spring: { bounce: 0.4 } }]));

  function points(dim, n) {
    return Array.from({ length: n }, () => numbersArray(dim).map((x) => Math.round(x)));
  }

  /** The points and dimension of the last curve spec made (read back, they could run a getter). */
  let made = { n: 3, dim: 2 };

  function curveSpec() {
    const kind = chance(0.9) ? pick(KINDS) : value();
    const dim = chance(0.5) ? 2 : 3;
    const n = kind === "bezier" ? pick([4, 7, 3, 5]) : pick([2, 3, 4, 5, 6, 1, 0]);
    made = { n, dim };
    if (chance(0.08)) return value();
    const plain = chance(0.9);
    const spec = { kind, points: plain ? points(dim, n) : value() };
    if (chance(0.25) && plain && n > 0) {
      const rows = spec.points;
      const k = int(rows.length);
      rows[k] = chance(0.5) && Array.isArray(rows[k]) ? withGetter(rows[k]) : rows[k];
      if (chance(0.5)) spec.points = withGetter(rows);
    }
    if (chance(0.3)) spec.closed = chance(0.9) ? chance(0.5) : value();
    if (kind === "hermite" || chance(0.05)) spec.tangents = chance(0.85) ? points(dim, n) : value();
    if (chance(0.2)) spec.alpha = chance(0.8) ? random() : value();
    if (chance(0.15)) spec.tension = chance(0.8) ? random() * 2 - 1 : value();
    if (chance(0.15)) spec.clamped = chance(0.8) ? chance(0.5) : value();
    if (chance(0.03)) spec[pick(["colour", "fps", "x".repeat(1500)])] = 1;
    if (chance(0.08)) {
      const key = pick(Object.keys(spec));
      const inner = spec[key];
      const trap = hostileGetter();
      Object.defineProperty(spec, key, { get() { trap.call(this); return inner; }, enumerable: true });
    }
    if (chance(0.03)) return new Proxy(spec, { get(t, k) { if (chance(0.3)) throw new Error("spec trap"); return t[k]; } });
    return spec;
  }

  function animationSpec() {
    if (chance(0.08)) return value();
    const path = curveSpec();
    const duration = pick([1, 2, 0.5, 10]);
    const spec = { path, duration: chance(0.85) ? duration : value() };
    const { n, dim } = made;
    if (chance(0.2)) spec.keyTimes = chance(0.7) ? Array.from({ length: n }, (_, i) => (i * duration) / Math.max(1, n - 1)) : value();
    if (chance(0.3)) spec.speed = chance(0.9) ? pick(["keyed", "constant"]) : value();
    if (chance(0.4)) spec.ease = ease();
    if (chance(0.3)) spec.loop = chance(0.9) ? pick(["once", "repeat", "pingpong"]) : value();
    if (chance(0.3)) spec.orient = chance(0.9) ? pick(["fixed", "path"]) : value();
    if (chance(0.2)) spec.rotations = chance(0.6) ? Array.from({ length: n }, () => (dim === 3 ? [0, 0, 0, 1] : random())) : value();
    if (chance(0.2)) spec.channels = chance(0.6) ? { scale: Array.from({ length: n }, () => random()) } : chance(0.5) ? { opacity: trackSpec() } : { [pick(["a", "é😀", "x".repeat(1100)])]: value() };
    if (chance(0.1)) spec.rotations = trackSpec();
    if (chance(0.15)) {
      delete spec.speed;
      delete spec.ease;
      spec.timing = chance(0.7) ? { keys: [{ time: 0, value: 0 }, { time: duration * random(), value: random() * 1.4 - 0.2 }, { time: duration, value: 1 }], interpolation: pick(INTERPOLATIONS) } : trackSpec();
    }
    return spec;
  }

  const INTERPOLATIONS = ["hold", "linear", "bezier", ...EASES];
  const HANDLES = ["free", "aligned", "vector", "auto", "auto-clamped", "monotone", "tcb"];
  const EXTRAPOLATIONS = ["constant", "linear", "cycle", "cycle-offset", "mirror"];

  function trackSpec() {
    if (chance(0.08)) return value();
    const n = pick([1, 2, 3, 4, 6, 0]);
    const dim = pick([0, 1, 2, 4]); // 0: number values
    const v = () => (dim === 0 ? Math.round(random() * 100) : numbersArray(dim));
    let time = random() * 4 - 2;
    const keys = Array.from({ length: n }, () => {
      time += chance(0.95) ? 0.1 + random() * 2 : -1;
      const key = { time: chance(0.95) ? time : value(), value: chance(0.95) ? v() : value() };
      if (chance(0.4)) key.interpolation = chance(0.9) ? pick(INTERPOLATIONS) : ease();
      if (chance(0.5)) key.handles = chance(0.9) ? pick(HANDLES) : value();
      if (key.handles === "free" || key.handles === "aligned" || chance(0.05)) {
        key.in = chance(0.9) ? [-random(), v()] : value();
        key.out = chance(0.9) ? [random() * 3, v()] : value();
      }
      if (key.handles === "tcb" || chance(0.05)) for (const f of ["tension", "continuity", "bias"]) if (chance(0.5)) key[f] = chance(0.8) ? random() * 2 - 1 : value();
      return chance(0.97) ? key : withGetter(key);
    });
    const spec = { keys: chance(0.9) ? keys : value() };
    if (chance(0.2)) spec.interpolation = chance(0.9) ? pick(INTERPOLATIONS) : value();
    if (chance(0.2)) spec.handles = chance(0.9) ? pick(HANDLES) : value();
    if (chance(0.4)) spec.before = chance(0.9) ? pick(EXTRAPOLATIONS) : value();
    if (chance(0.4)) spec.after = chance(0.9) ? pick(EXTRAPOLATIONS) : value();
    if (chance(0.03)) spec[pick(["colour", "dim"])] = 1;
    return spec;
  }
  const time = () => mostly(0.8, () => random() * 20 - 10);

  const ARGS = {
    "new Track": () => [trackSpec()],
    "Track.valueAt": () => [time()],
    "Track.derivativeAt": () => [time()],
    "Track.sample": () => [time(), time(), small()],
    "Track.sampleView": () => [time(), time(), small()],
    "Track.range": () => [time(), time()],
    "Track.toWebAnimation": () => [mostly(0.6, () => pick(["opacity", "z-index", "--x"]))],
    "Track.toCssKeyframes": () => [mostly(0.6, () => pick(["fade", "a"])), mostly(0.6, () => pick(["opacity", "--x"]))],
    "new Curve": () => [curveSpec()],
    "new Animation": () => [animationSpec()],
    sampleEase: () => [ease(), small()],
    basisMatrix: () => [mostly(0.6, () => pick(KINDS))],
    blend: () => [mostly(0.6, () => pick(KINDS)), u()],
    interpolateQuaternions: () => [quats(), mostly(0.7, () => chance(0.5)), mostly(0.7, () => pick(["slerp", "squad", "naive"])), u()],
    rotationAxes: () => [mostly(0.5, () => [0, 0, Math.SQRT1_2, Math.SQRT1_2])],
    "Curve.derivativeAt": () => [u(), mostly(0.6, () => pick([1, 2]))],
    "Curve.sample": () => [small()],
    "Curve.segmentBasis": () => [mostly(0.7, () => int(4)), mostly(0.7, () => random())],
    "Curve.sampleEvenly": () => [small()],
    "Curve.curvatureComb": () => [small()],
    "Curve.flatten": () => [positive()],
    "Curve.flattenTree": () => [positive()],
    "Curve.flattenTolerance": () => [positive()],
    "Curve.pointsAtDistances": () => [numbers()],
    "Curve.nearest": () => [point()],
    "Animation.sampleStates": () => [numbers()],
    "Animation.statesView": () => [numbers()],
    "Animation.inbetweens": () => [mostly(0.6, () => pick([1, 12, 24, 60]))],
    "Animation.toCssKeyframes": () => [mostly(0.6, () => pick(["glide", "a", "_x1"]))],
    "Animation.matchVelocity": () => [mostly(0.7, () => int(5))],
    "Animation.trackData": () => [mostly(0.8, () => pick(["timing", "rotation", "scale", "opacity", "glide"]))],
    "Animation.toTracks": () => [],
    checkTask: () => [
      mostly(0.7, () => ({ conditions: Array.from({ length: 1 + int(3) }, () => pick([
        { passes: point(), between: [mostly(0.8, () => random()), mostly(0.8, () => 1 + random())], within: mostly(0.8, positive) },
        { arrives: "still", within: mostly(0.5, positive) }, { overshoot: "none" }, { continuity: mostly(0.8, () => pick(["C0", "G1", "C1", "C2"])) },
        { inside: mostly(0.8, () => [-10, -10, 300, 200]) }, { length: mostly(0.8, () => [0, 400]) }, { speed: "constant", within: mostly(0.8, () => 0.01) },
      ])) })),
      mostly(0.7, () => pick(animationSpecs)),
    ],
  };
  const argsFor = (t) => {
    const shaped = ARGS[t.name];
    let args = shaped && chance(0.9) ? shaped() : Array.from({ length: t.arity }, () => (t.arity ? u() : value()));
    if (chance(0.1)) args = args.slice(0, int(args.length + 1)); // missing arguments
    if (chance(0.05)) args.push(value()); // an extra one
    return args;
  };

  // --- Checks. ---
  const finite = (x) => typeof x === "number" && Number.isFinite(x);
  function allFinite(v, depth = 0) {
    if (typeof v === "number") return Number.isFinite(v);
    if (v instanceof Float64Array) return v.every(Number.isFinite);
    if (depth < 3 && Array.isArray(v)) return v.every((x) => allFinite(x, depth + 1));
    if (depth < 3 && v && typeof v === "object") return Object.values(v).every((x) => typeof x === "string" || allFinite(x, depth + 1));
    return true;
  }

  /** Why the answer `r` of target `t` on receiver `self` (of `dim`) is wrong, or "". */
  function wrong(t, r, self, dim, args) {
    const state = dim === 2 ? 3 : 7;
    const f64 = r instanceof Float64Array;
    const n = (k) => (f64 && r.length === k ? "" : `expected ${k} numbers, got ${f64 ? r.length : typeof r}`);
    const multiple = (k) => (f64 && r.length % k === 0 ? "" : `expected a multiple of ${k} numbers`);
    // A track's slope is infinite where a handle is vertical (no time offset).
    const vertical = (self instanceof Track && ["derivativeAt", "continuity"].includes(t.name.slice(6))) || t.name === "Animation.motionContinuity" || t.name.endsWith(".toWebAnimation");
    if (!vertical && !allFinite(r)) return "a number that is not finite";
    const key = t.name.replace(/^(Curve|Animation|Track)\./, "");
    switch (t.name) {
      case "new Curve": return r instanceof Curve && (r.dim === 2 || r.dim === 3) ? "" : "not a Curve";
      case "new Animation": return r instanceof Animation ? "" : "not an Animation";
      case "new Track": return r instanceof Track && r.dim >= 1 && r.dim <= 4 ? "" : "not a Track";
      case "sampleEase": return n(args[1]);
      case "basisMatrix": return Array.isArray(r) && r.length === 4 && r.every((row) => row.length === 4) ? "" : "not 4×4";
      case "blend": return n(4);
      case "interpolateQuaternions": return n(4) || (Math.abs(Math.hypot(...r) - 1) < 1e-9 ? "" : "not a unit quaternion");
      case "rotationAxes": return n(9);
      case "easeNames": return Array.isArray(r) && r.every((s) => typeof s === "string") ? "" : "not names";
      case "checkTask": return typeof r.pass === "boolean" && Array.isArray(r.results) && r.results.every((x) => typeof x.pass === "boolean" && finite(x.measured)) && r.pass === r.results.every((x) => x.pass) ? "" : "not { pass, results }";
    }
    if (self instanceof Curve) {
      switch (key) {
        case "pointAt": case "derivativeAt": case "curvatureVectorAt": case "pointAtDistance": return n(dim);
        case "sample": case "sampleEvenly": return n(args[0] * dim);
        case "curvatureComb": return n(args[0] * 2 * dim);
        case "pointsAtDistances": case "flatten": case "flattenTolerance": case "toBezier": return multiple(dim);
        case "flattenTree": return multiple(4 + 2 * dim);
        case "nearest": return finite(r.u) && r.u >= 0 && r.u <= 1 && r.distance >= 0 ? "" : "not { u, distance }";
        case "deCasteljau": return r.length === 4 && r.every((l, i) => l.length === (4 - i) * dim) ? "" : "not 4 levels";
        case "split": return r.length === 2 && r.every((h) => h.length === 4 * dim) ? "" : "not 2 halves";
        case "continuity": return Array.isArray(r) && r.every((j) => ["C2", "C1", "G1", "C0", "none"].includes(j.class)) ? "" : "not joints";
        case "toSvgPath": return typeof r === "string" ? "" : "not a string";
        case "segmentBasis": return r.geometry instanceof Float64Array && r.geometry.length === 4 * dim && r.matrix.length === 4 && r.rows.length === 4 && r.point.length === dim && r.blend.length === 4 ? "" : "not { basis, rows, matrix, geometry, T, blend, point }";
        case "length": case "distanceAt": case "uAtDistance": case "curvatureAt": case "dim": case "segmentCount": return finite(r) ? "" : "not a number";
      }
    }
    if (self instanceof Track) {
      const value = (v) => (typeof v === "number" || (v instanceof Float64Array && v.length === self.dim) ? "" : "not a value");
      switch (key) {
        case "valueAt": case "derivativeAt": return value(r);
        case "sample": return n(args[2] * self.dim);
        case "sampleView": return n(args[2] * self.dim) || (r.buffer === wasmMemory.buffer ? "" : "not a view of wasm memory");
        case "range": return value(r.min) || value(r.max) || (r.min <= r.max || r.min.every?.((x, j) => x <= r.max[j]) ? "" : "min above max");
        case "overshoot": return Array.isArray(r) && r.every((o) => !value(o.above) && !value(o.below)) ? "" : "not overshoots";
        case "resolvedKeys": return Array.isArray(r) && r.every((k) => !value(k.value) && HANDLES.includes(k.handles)) ? "" : "not keys";
        case "toBezier": return r.points instanceof Float64Array && r.points.length === 4 * (1 + self.dim) * r.exact.length ? "" : "not stretches";
        case "continuity": return Array.isArray(r) && r.every((j) => ["C2", "C1", "G1", "C0", "none"].includes(j.class)) ? "" : "not joints";
        case "dim": case "start": case "end": return finite(r) ? "" : "not a number";
        case "toCssKeyframes": return typeof r === "string" ? "" : "not a string";
        case "toWebAnimation": return Array.isArray(r.keyframes) && r.keyframes.every((k) => finite(k.offset) && k.offset >= 0 && k.offset <= 1) && finite(r.options.duration) && [1, Infinity].includes(r.options.iterations) ? "" : "not { keyframes, options }";
      }
    }
    if (self instanceof Animation) {
      switch (key) {
        case "positionAt": return n(dim);
        case "stateAt": return n(state);
        case "stateView": return n(state) || (r.buffer === wasmMemory.buffer ? "" : "not a view of wasm memory");
        case "sampleStates": case "statesView": case "inbetweens": return multiple(state);
        case "toCssKeyframes": case "toGltf": case "easeCss": return typeof r === "string" ? "" : "not a string";
        case "toWebAnimation": return Array.isArray(r.keyframes) && r.keyframes.every((k) => finite(k.offset) && k.offset >= 0 && k.offset <= 1) && finite(r.options.duration) && [1, Infinity].includes(r.options.iterations) ? "" : "not { keyframes, options }";
        case "motionContinuity": return Array.isArray(r) && r.every((j) => ["C2", "C1", "G1", "C0", "none"].includes(j.class)) ? "" : "not joints";
        case "toTracks": return r instanceof Animation && r.duration === self.duration ? "" : "not an Animation";
        case "matchVelocity": return r && Array.isArray(r.timing?.keys) && r.timing.keys.every((k) => finite(k.time) && finite(k.value)) ? "" : "not a timing";
        case "trackData": {
          // What it gives, a Track reads back into the same track.
          if (!r || !Array.isArray(r.keys)) return "not track data";
          // A channel's data, read back, is the channel: the same value at a time in the cycle.
          const t = new Track(r);
          const x = self.duration * 0.37;
          const channel = self.channelsAt(x)[args[0]];
          const same = typeof channel !== "number" || Object.is(channel, t.valueAt(x));
          t.free();
          return same ? "" : `read back as a track, not the channel: ${t.valueAt} vs ${channel}`;
        }
        case "distanceAt": case "speedAt": case "uAt": case "easeAt": case "duration": case "pathLength": return finite(r) ? "" : "not a number";
      }
    }
    return "";
  }

  // --- Answers against an independent computation in JS. ---
  /** A curve's Bézier form (toBezier) and its scale, computed once per curve. */
  const bezierOf = new WeakMap();
  function bezier(c) {
    if (!bezierOf.has(c)) {
      const points = c.toBezier();
      const scale = Math.max(1, ...points.map(Math.abs));
      bezierOf.set(c, { points, m: c.segmentCount, dim: c.dim, closed: c.closed, scale });
    }
    return bezierOf.get(c);
  }
  /** Q(u) by de Casteljau's construction on the Bézier form: u clamped or wrapped. */
  function bezierPoint(b, u) {
    u = b.closed ? u - Math.floor(u) : Math.min(1, Math.max(0, u));
    const i = Math.min(Math.floor(u * b.m), b.m - 1);
    const t = u * b.m - i;
    const out = [];
    for (let j = 0; j < b.dim; j++) {
      let p = [0, 1, 2, 3].map((k) => b.points[(3 * i + k) * b.dim + j]);
      while (p.length > 1) p = p.slice(1).map((x, k) => p[k] + (x - p[k]) * t);
      out.push(p[0]);
    }
    return out;
  }
  const apart = (a, b) => Math.hypot(...a.map((x, j) => x - b[j]));
  /** A point argument read without running page code: a typed array, else none. */
  const plainPoint = (p, dim) => (ArrayBuffer.isView(p) && !(p instanceof DataView) && p.length === dim ? [...p].map(Number) : null);

  /**
   * How an answer (of the right shape) disagrees with the same quantity computed in JS from
   * the curve's Bézier form: `pointAt` with de Casteljau's point, `sample`'s ends with the
   * curve's ends, `nearest`'s distance with the distance to its point and with the nearest of
   * 1,025 points along the curve, `length` with the polygons below and above it. Only for a
   * live curve given plain arguments (a getter may have freed it, a Proxy lie on a re-read).
   */
  function disagrees(t, r, self, dim, args) {
    if (ctx.hostile || !(self instanceof Curve)) return "";
    let b;
    try {
      b = bezier(self);
    } catch {
      return ""; // freed during the call
    }
    const tol = 1e-12 * b.scale;
    if (["Curve.pointAt", "Curve.sample", "Curve.length"].includes(t.name) || (t.name === "Curve.nearest" && plainPoint(args[0], dim))) stats.checked++;
    switch (t.name) {
      case "Curve.pointAt": {
        const d = apart([...r], bezierPoint(b, args[0]));
        return d <= tol ? "" : `pointAt(${args[0]}) is ${d} from de Casteljau's point`;
      }
      case "Curve.sample": {
        const ends = [apart([...r.subarray(0, dim)], bezierPoint(b, 0)), apart([...r.subarray(r.length - dim)], bezierPoint(b, 1))];
        return Math.max(...ends) <= tol ? "" : `sample's ends are ${ends} from the curve's`;
      }
      case "Curve.nearest": {
        const p = plainPoint(args[0], dim);
        if (!p) return "";
        const big = 1e-9 * Math.max(b.scale, ...p.map(Math.abs));
        const own = apart(bezierPoint(b, r.u), p);
        if (Math.abs(own - r.distance) > big) return `nearest: distance ${r.distance}, but its point is ${own} away`;
        let best = Infinity;
        for (let k = 0; k <= 1024; k++) best = Math.min(best, apart(bezierPoint(b, k / 1024), p));
        return r.distance <= best + big ? "" : `nearest: distance ${r.distance}, but a sampled point is ${best} away`;
      }
      case "Curve.length": {
        let chords = 0;
        let hull = 0;
        for (let k = 0; k < 1024; k++) chords += apart(bezierPoint(b, k / 1024), bezierPoint(b, (k + 1) / 1024));
        for (let k = 0; k + 1 < b.points.length / dim; k++) hull += apart([...b.points.subarray(k * dim, (k + 1) * dim)], [...b.points.subarray((k + 1) * dim, (k + 2) * dim)]);
        return r >= chords - tol && r <= hull + tol ? "" : `length ${r} outside [${chords}, ${hull}], the inscribed and control polygons`;
      }
    }
    return "";
  }

  function named(e) {
    if (!(e instanceof Error) || e.constructor !== Error) return false;
    const m = /^([^.[:\s]+)[^:]*: \S/.exec(e.message);
    return m !== null && NAMES.has(m[1]);
  }

  const fail = (i, t, args, what) => {
    if (failures.length < maxFailures) failures.push(`case ${i} (seed ${seed}): ${t.name}(${args.map((a) => describe(a)).join(", ")}): ${what}`);
  };

  function works() {
    const c = new Curve({ kind: "linear", points: [[0, 0], [10, 0]] });
    const p = c.pointAt(0.5);
    c.free();
    return p[0] === 5 && p[1] === 0;
  }

  // --- The run. ---
  // The warm-up: what the memory-growing getters build, and the calls that take the most
  // memory of all (the flatness recursion at its 2^20 points), once on each fixture.
  const before = memory();
  new Curve({ kind: "linear", points: BIG }).free();
  for (const c of fixtures.Curve ?? []) {
    for (const f of [() => c.flattenTree(1e-12), () => c.flatten(5e-324)]) {
      try {
        f();
      } catch {
        // Too small for this curve: an error once the recursion reaches its limit.
      }
    }
  }
  let warm = memory();
  const warmAt = Math.floor(cases * warmup);
  for (let i = 0; i < cases; i++) {
    if (i === warmAt) warm = memory();
    const grown = memory();
    const t = pick(targets);
    ctx.hostile = false;
    const args = argsFor(t);
    const fresh = t.cls && !t.construct && (ctx.hostile || chance(0.05)) ? make(t.cls, int(4)) : null;
    let self = !t.cls || t.construct ? null : fresh ?? pick(fixtures[t.cls]);
    const dim = self instanceof Curve || self instanceof Track ? self.dim : self instanceof Animation ? self.positionAt(0).length : 0;
    // Now and then a receiver that is not one: freed, of another class, or a plain object.
    const other = classes.map(([c]) => c).find((c) => c !== t.cls);
    const foreign = self && chance(0.03) ? pick([dead[t.cls], other ? pick(fixtures[other]) : {}, { __wbg_ptr: 8 }, {}, ...forged[t.cls]]) : null;
    if (foreign) self = foreign;
    // A live receiver whose `__wbg_ptr` was overwritten still answers as itself.
    else if (self && chance(0.02)) self.__wbg_ptr = pick([0, 8, -1, 2 ** 32 - 8, "8", pick(Object.values(fixtures).flat()).__wbg_ptr]);
    ctx.receiver = self;
    stats.calls[t.name] = (stats.calls[t.name] ?? 0) + 1;
    stats.cases++;
    let r, error = null;
    try {
      if (t.construct) r = new t.construct(...args);
      else if (t.getter) r = t.getter.call(self);
      else if (t.method) r = t.method.apply(self, args);
      else r = t.call(args);
    } catch (e) {
      error = e;
    }
    ctx.receiver = null;
    if (foreign && !error) fail(i, t, args, "answered on a receiver that is not a live object of its class");
    if (error) {
      stats.errors++;
      if (!named(error)) fail(i, t, args, `threw ${error?.constructor?.name}: ${String(error?.message ?? error).slice(0, 200)}`);
    } else {
      stats.answers++;
      const why = wrong(t, r, self, dim, args) || disagrees(t, r, self, dim, args);
      if (why) fail(i, t, args, `answered wrongly: ${why}`);
      if (t.construct || t.name === "Animation.toTracks") r.free();
    }
    if (i >= warmAt && memory() > grown + slack) fail(i, t, args, `grew wasm memory after the warm-up, ${grown} → ${memory()}`);
    if (fresh) {
      try {
        fresh.free();
      } catch {
        // A getter freed it already.
      }
    }
    if (error instanceof WebAssembly.RuntimeError || (i % 100 === 0 && !works())) {
      fail(i, t, args, "the module stopped working");
      break;
    }
    if (failures.length >= maxFailures) break;
  }
  const after = memory();
  const ok = works();
  for (const list of Object.values(fixtures)) for (const f of list) f.free();
  for (const d of Object.values(dead)) d.free(); // freeing twice does nothing
  for (const [cls, d] of dressed) core[cls].prototype.free.call(d);
  if (!ok) failures.push("the module does not work after the run");
  return { ...stats, targets: targets.map((t) => t.name), memory: { before, warm, after }, failures };
}
