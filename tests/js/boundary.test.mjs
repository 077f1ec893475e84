// The JS boundary holds for every JS value: the defects found at it, each reproduced here.
// Arguments are read once, in JS, into arrays JS owns, before wasm allocates anything, and
// each wrong value is an Error naming the argument; views never alias live memory.
import { test } from "node:test";
import assert from "node:assert/strict";
import core, { wasm } from "./core.mjs";

const { Curve, Animation, basisMatrix, blend, interpolateQuaternions } = core;
const KEYS = [[0, 0], [100, 50], [200, 0], [300, 80]];
const PATH = { kind: "catmull-rom", points: KEYS };
const QUATS = [0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2];
const memory = () => wasm.memory.buffer.byteLength;

/** The module still works: a fixed curve answers, a fresh one builds. */
function works() {
  const c = new Curve({ kind: "linear", points: [[0, 0], [10, 0]] });
  assert.deepEqual([...c.pointAt(0.5)], [5, 0]);
  c.free();
}

/** The Error `f` throws; it must be an Error, never a RuntimeError (a trap) or TypeError. */
function thrown(f) {
  try {
    f();
  } catch (e) {
    assert.equal(e.constructor, Error, `${e.constructor.name}: ${e.message}`);
    return e.message;
  }
  assert.fail("did not throw");
}

/** Build a few large curves: each grows wasm memory (once per size class). */
function growMemory() {
  const before = memory();
  for (let n = 1 << 14; memory() === before; n *= 2) {
    new Curve({ kind: "linear", points: Array.from({ length: n }, (_, i) => [i, i]) }).free();
  }
}

test("1: a getter that changes the length while it is copied: read once, no trap", () => {
  const c = new Curve(PATH);
  const expected = [...c.pointsAtDistances([1, 2])];
  const a = [1, 2];
  Object.defineProperty(a, 1, { get() { a.length = 2 ** 27; return 2; } });
  assert.deepEqual([...c.pointsAtDistances(a)], expected, "the length as read before the copy");
  const b = [1, 2, 3];
  Object.defineProperty(b, 0, { get() { b.length = 0; return 1; } });
  assert.match(thrown(() => c.pointsAtDistances(b)), /^distances\[1\]: must be a number, got undefined$/);
  assert.match(thrown(() => c.nearest({ length: -1 })), /^point: must be an array or typed array of numbers, got object/);
  assert.match(thrown(() => c.nearest({ length: 2 ** 28 })), /^point: must be an array or typed array of numbers, got object/);
  assert.match(thrown(() => c.nearest(Object.assign([], { length: 2 ** 28 }))), /^point: must have at most 3 numbers, got 268435456$/);
  for (let k = 0; k < 3000; k++) {
    const d = [1, 2];
    Object.defineProperty(d, 1, { get() { d.length = 2 ** 27; return 2; } });
    c.pointsAtDistances(d);
  }
  c.free(); // not poisoned: no borrow was left behind
  works();
});

test("2: a getter that grows wasm memory during the copy: the result is still right", () => {
  const c = new Curve(PATH);
  const plain = [10, 20, 30, 40, 50, 60, 70, 80];
  const expected = [...c.pointsAtDistances(plain)];
  const a = [...plain];
  Object.defineProperty(a, 3, { get() { growMemory(); return 40; } });
  const before = memory();
  assert.deepEqual([...c.pointsAtDistances(a)], expected);
  assert.ok(memory() > before, "memory did grow during the call");
  const t = [0, 0.5, 1];
  const anim = new Animation({ path: PATH, duration: 2 });
  const states = [...anim.sampleStates(t)];
  const g = [...t];
  Object.defineProperty(g, 1, { get() { growMemory(); return 0.5; } });
  assert.deepEqual([...anim.sampleStates(g)], states);
  assert.deepEqual([...anim.statesView(g)], states);
  anim.free();
  c.free();
  works();
});

test("3: rejected array arguments do not leak wasm memory", () => {
  const c = new Curve(PATH);
  const big = new Float64Array(1e6);
  c.pointsAtDistances(big); // warm up: the largest output once
  const before = memory();
  for (let k = 0; k < 20; k++) {
    assert.match(thrown(() => c.pointsAtDistances(new BigInt64Array(1e6))), /^distances: must be an array or typed array of numbers, got BigInt64Array/);
  }
  const throwing = Array.from({ length: 1e6 }, () => 1);
  Object.defineProperty(throwing, 1e6 - 1, { get() { throw new Error("boom"); } });
  for (let k = 0; k < 20; k++) {
    assert.match(thrown(() => c.pointsAtDistances(throwing)), /^distances\[999999\]: could not be read: Error: boom/);
  }
  const nan = new Float64Array(1e6);
  nan[1e6 - 1] = NaN;
  for (let k = 0; k < 20; k++) {
    assert.match(thrown(() => c.pointsAtDistances(nan)), /^distances\[999999\]: must be a finite number, got NaN/);
  }
  assert.equal(memory(), before, "no growth from 60 rejected 1e6-number arguments");
  c.free();
  works();
});

test("4: a string parameter given a non-string is a named Error, never a trap", () => {
  const a = new Animation({ path: PATH, duration: 2 });
  for (const v of [5, null, undefined, {}, [], 1n, Symbol("s"), true, () => "x"]) {
    assert.match(thrown(() => basisMatrix(v)), /^kind: must be a string, got /);
    assert.match(thrown(() => blend(v, 0.5)), /^kind: must be a string, got /);
    assert.match(thrown(() => a.toCssKeyframes(v)), /^name: must be a string, got /);
    assert.match(thrown(() => interpolateQuaternions(QUATS, false, v, 0.5)), /^mode: must be a string, got /);
  }
  assert.match(thrown(() => basisMatrix(5)), /^kind: must be a string, got number$/);
  assert.match(thrown(() => basisMatrix(null)), /^kind: must be a string, got null$/);
  assert.match(thrown(() => basisMatrix("x".repeat(1e6))), /^kind: must be a string of at most 1024 characters, got 1000000$/);
  const before = memory();
  for (let k = 0; k < 3000; k++) {
    thrown(() => basisMatrix(5));
    thrown(() => a.toCssKeyframes(5));
    thrown(() => blend({}, 0.5));
    thrown(() => interpolateQuaternions(QUATS, false, 5, 0.5));
  }
  assert.equal(memory(), before);
  a.free();
  works();
});

test("5: wrong types are rejected, not coerced, and the error names the argument", () => {
  const c = new Curve(PATH);
  const a = new Animation({ path: PATH, duration: 2 });
  const CASES = [
    [() => c.pointAt(null), /^u: must be a number, got null$/],
    [() => c.pointAt(undefined), /^u: must be a number, got undefined$/],
    [() => c.pointAt("0.5"), /^u: must be a number, got string$/],
    [() => c.pointAt([0.5]), /^u: must be a number, got array$/],
    [() => c.pointAt(true), /^u: must be a number, got boolean$/],
    [() => c.pointAt(1n), /^u: must be a number, got bigint$/],
    [() => c.pointAt(Symbol("u")), /^u: must be a number, got symbol$/],
    [() => c.pointAt(new Number(0.5)), /^u: must be a number, got object$/],
    [() => c.pointAt(NaN), /^u: must be a finite number, got NaN$/],
    [() => c.derivativeAt(0.5, "1"), /^order: must be a number, got string$/],
    [() => c.nearest("12"), /^point: must be an array or typed array of numbers, got string$/],
    [() => c.nearest([1, "2"]), /^point\[1\]: must be a number, got string$/],
    [() => c.nearest([1, 2n]), /^point\[1\]: must be a number, got bigint$/],
    [() => c.nearest(new BigInt64Array(2)), /^point: must be an array or typed array of numbers, got BigInt64Array$/],
    [() => c.nearest(new DataView(new ArrayBuffer(16))), /^point: must be an array or typed array of numbers, got DataView$/],
    [() => c.pointsAtDistances(5), /^distances: must be an array or typed array of numbers, got number$/],
    [() => c.pointsAtDistances([1, 2, 3, NaN]), /^distances\[3\]: must be a finite number, got NaN$/],
    [() => c.pointsAtDistances([1, , 3]), /^distances\[1\]: must be a number, got undefined$/],
    [() => c.sample(null), /^count: must be a number, got null$/],
    [() => c.sample("10"), /^count: must be a number, got string$/],
    [() => c.flatten(undefined), /^epsilon: must be a number, got undefined$/],
    [() => interpolateQuaternions(QUATS, "true", "slerp", 0.5), /^closed: must be a boolean, got string$/],
    [() => interpolateQuaternions(QUATS, 1, "slerp", 0.5), /^closed: must be a boolean, got number$/],
    [() => interpolateQuaternions("0001", false, "slerp", 0.5), /^keys: must be an array or typed array of numbers, got string$/],
    [() => core.rotationAxes(null), /^q: must be an array or typed array of numbers, got null$/],
    [() => blend("bezier", "0.5"), /^t: must be a number, got string$/],
    [() => core.sampleEase("linear", "10"), /^count: must be a number, got string$/],
    [() => a.positionAt("1"), /^t: must be a number, got string$/],
    [() => a.sampleStates(1), /^times: must be an array or typed array of numbers, got number$/],
    [() => a.statesView({ length: 1, 0: 1 }), /^times: must be an array or typed array of numbers, got object$/],
    [() => a.inbetweens(null), /^fps: must be a number, got null$/],
    [() => a.easeAt(false), /^tau: must be a number, got boolean$/],
  ];
  for (const [f, pattern] of CASES) {
    assert.match(thrown(f), pattern);
    works();
  }
  // Typed arrays of numbers of any kind are read as numbers.
  assert.equal(c.nearest(new Float32Array([100, 50])).distance, c.nearest([100, 50]).distance);
  assert.equal(c.nearest(new Int16Array([100, 50])).distance, c.nearest([100, 50]).distance);
  assert.deepEqual(c.pointAt(-0), c.pointAt(0));
  a.free();
  c.free();
});

test("6: stale views can only ever write into memory nobody reads", () => {
  const a = new Animation({ path: PATH, duration: 2, loop: "repeat" });
  const stale = [a.stateView(0.5), a.statesView([0, 1])];
  for (let n = 4; n <= 5000; n *= 2) {
    stale.push(a.statesView(Array.from({ length: n }, (_, i) => i / n)));
  }
  // Views taken after the arena's last growth: these stay attached to wasm memory.
  stale.push(a.stateView(0.7), a.statesView([0, 0.5, 1]));
  a.free();
  const reference = new Curve(PATH);
  const expected = [...reference.pointAt(0.3)];
  // The views the last calls gave are still attached (memory has not grown since): the
  // writes below reach wasm memory, into the arena nothing else uses.
  const attached = () => stale.filter((v) => v.length > 0).length;
  assert.ok(attached() >= 3, `${attached()} of ${stale.length} stale views attached`);
  const curves = [];
  let written = 0;
  for (let k = 0; k < 200; k++) {
    written += attached();
    for (const v of stale) if (v.length) v.fill(1e300);
    curves.push(new Curve(PATH));
    for (const v of stale) if (v.length) v.fill(NaN);
  }
  assert.ok(written >= 200, `only ${written} writes through stale views`);
  for (const c of curves) {
    assert.deepEqual([...c.pointAt(0.3)], expected);
    c.free();
  }
  reference.free();
  // The views of one call are the same memory from call to call, whatever the object.
  const b = new Animation({ path: PATH, duration: 2 });
  const c = new Animation({ path: PATH, duration: 2 });
  assert.equal(b.stateView(0).byteOffset, c.stateView(1).byteOffset);
  b.free();
  c.free();
  works();
});

test("found by the fuzz: answers that were not finite are errors or finite", () => {
  assert.match(thrown(() => blend("bspline", 1e308)), /^t: must be in \[0, 1\], got 1e\+308$/);
  assert.match(thrown(() => blend("bezier", -0.5)), /^t: must be in \[0, 1\], got -0.5$/);
  assert.deepEqual([...blend("bezier", 1)], [0, 0, 0, 1]);
  assert.match(thrown(() => core.rotationAxes(new Int32Array(4))), /^q: must not be zero$/);
  const huge = core.rotationAxes([0, 0, 1e308, 1e308]);
  const unit = core.rotationAxes([0, 0, 1, 1]);
  assert.ok(huge.every(Number.isFinite));
  for (let i = 0; i < 9; i++) assert.ok(Math.abs(huge[i] - unit[i]) < 1e-15);
  works();
});

test("a spec is read within limits: 2^24 numbers, strings of 1024 characters, getters caught", () => {
  const before = memory();
  const CASES = [
    [() => new Curve({ kind: "linear", points: [new Float64Array(2 ** 24 + 1)] }), /^spec: too large to read: more than 16777216 numbers$/],
    [() => { const a = []; a.length = 2 ** 32 - 1; return new Curve({ kind: "linear", points: a }); }, /^spec: too large to read/],
    [() => new Curve({ kind: "x".repeat(2000), points: KEYS }), /^kind: invalid type: a string of 2000 characters, expected a string$/],
    [() => new Curve({ ...PATH, ["k".repeat(2000)]: 1 }), /^spec: invalid type: an object with a key of 2000 characters/],
    [() => new Curve({ kind: "linear", get points() { throw new Error("nope"); } }), /^spec: could not be read: Error: nope$/],
    [() => new Curve(new Proxy({}, { ownKeys() { throw new TypeError("keys"); } })), /^spec: could not be read: TypeError: keys$/],
    [() => core.sampleEase({ get steps() { throw 5; } }, 3), /^ease: could not be read: a thrown number$/],
  ];
  for (const [f, pattern] of CASES) {
    assert.match(thrown(f), pattern);
    works();
  }
  assert.ok(memory() - before <= 65536, "rejected before anything large is copied into wasm memory");
  // A getter that builds a curve of its own while the spec is read: the encoder is re-entrant.
  const spec = { kind: "linear", get points() { new Curve(PATH).free(); return [[0, 0], [10, 0]]; } };
  const c = new Curve(spec);
  assert.deepEqual([...c.pointAt(0.5)], [5, 0]);
  c.free();
});

test("found by the long fuzz: a point far out is an error, not an infinite distance", () => {
  const c = new Curve({ kind: "bezier", points: [[0, 0, 0], [10, 20, 5], [30, 20, -5], [40, 0, 0]] });
  assert.match(thrown(() => c.nearest(new Float64Array([0, 1e308, 0]))), /^point\[1\]: must be within ±1e\+100, got 1e\+308$/);
  const { u, distance } = c.nearest([0, 1e100, 0]);
  assert.ok(Number.isFinite(u) && Number.isFinite(distance));
  c.free();
  works();
});

test("a getter that frees the receiver: a named Error, and the object is freed when the call ends", () => {
  const call = () => {
    const c = new Curve(PATH);
    const d = [1, 2, 3];
    Object.defineProperty(d, 1, { get() { c.free(); return 2; } });
    const message = thrown(() => c.pointsAtDistances(d));
    assert.match(message, /^distances\[1\]: could not be read: Error: attempted to take ownership/);
    assert.throws(() => c.pointAt(0.5), /^Error: this: must be a Curve that has not been freed$/, "the object is gone");
  };
  for (let k = 0; k < 50; k++) call(); // warm up
  const before = memory();
  for (let k = 0; k < 2000; k++) call();
  assert.equal(memory(), before, "no object is left behind");
  // And one that calls into the receiver while it is being read.
  const a = new Animation({ path: PATH, duration: 2 });
  const t = [0, 0.5, 1];
  const expected = [...a.sampleStates(t)];
  Object.defineProperty(t, 1, { get() { a.statesView([0.25, 0.75]); a.stateAt(0.1); return 0.5; } });
  assert.deepEqual([...a.statesView(t)], expected);
  a.free();
  works();
});

test("a forged receiver never reaches wasm: the pointer is kept where JS cannot write it", () => {
  const c = new Curve(PATH);
  const a = new Animation({ path: PATH, duration: 2 });
  const at = [...c.pointAt(0.5)];
  // An overwritten pointer is ignored: the curve answers as itself, and frees itself.
  for (const forged of [8, 12345, -1, 2 ** 32 - 8, a.__wbg_ptr, "8", null]) {
    c.__wbg_ptr = forged;
    assert.deepEqual([...c.pointAt(0.5)], at, `__wbg_ptr = ${forged}`);
  }
  // Another class's object dressed as a Curve, or a bare object carrying a live pointer.
  const dressed = new Animation({ path: PATH, duration: 2 });
  Object.setPrototypeOf(dressed, Curve.prototype);
  const copies = [dressed, Object.assign(Object.create(Curve.prototype), { __wbg_ptr: c.__wbg_ptr })];
  Object.defineProperty(copies[1], "__wbg_ptr", { get: () => a.__wbg_ptr });
  for (const fake of copies) assert.match(thrown(() => fake.pointAt(0.5)), /^this: must be a Curve that has not been freed$/);
  assert.match(thrown(() => dressed.free()), /^this: must be a Curve$/);
  copies[1].free(); // like a freed curve's: frees nothing
  assert.deepEqual([...c.pointAt(0.5)], at, "the curve whose pointer was copied still answers");
  assert.deepEqual([...a.stateAt(0)], [...a.stateAt(0)], "the animation was not freed as a curve");
  c.free();
  assert.match(thrown(() => c.pointAt(0.5)), /^this: must be a Curve that has not been freed$/);
  c.__wbg_ptr = 8;
  assert.match(thrown(() => c.pointAt(0.5)), /^this: must be a Curve that has not been freed$/);
  c.free(); // a freed curve with a forged pointer frees nothing
  a.free();
  works();
});

test("review 25: the glue's own helpers are not reachable, and a frozen object frees", () => {
  // Animation.__wrap(n) made any number a live Animation; __destroy_into_raw() forgot one.
  for (const C of [Curve, Animation, core.Track]) {
    assert.equal(C.__wrap, undefined, `${C.name}.__wrap`);
    assert.equal(C.prototype.__destroy_into_raw, undefined, `${C.name}.prototype.__destroy_into_raw`);
  }
  const a = new Animation({ path: PATH, duration: 2 });
  const t = a.toTracks(); // the glue still wraps what wasm returns
  assert.deepEqual([...t.positionAt(1)], [...a.positionAt(1)]);
  t.free();
  a.free();
  // free() of a frozen (or sealed, or read-only-pointer) object frees it, now.
  const before = memory();
  for (let k = 0; k < 50; k++) {
    const c = new Curve({ kind: "linear", points: Array.from({ length: 20000 }, (_, i) => [i, i]) });
    if (k % 3 === 0) Object.freeze(c);
    else if (k % 3 === 1) Object.seal(c);
    else Object.defineProperty(c, "__wbg_ptr", { writable: false });
    c.free();
    assert.match(thrown(() => c.pointAt(0.5)), /^this: must be a Curve that has not been freed$/);
  }
  assert.ok(memory() - before <= 8 * 2 ** 20, `wasm memory grew by ${(memory() - before) / 2 ** 20} MiB`);
  works();
});

test("review 25: lone surrogates in one string never pair with the next string's", () => {
  // Two lone halves in neighbouring strings were read as one character (U+10000), and every
  // string after them shifted by one: a valid spec's `path` read as `athk`.
  const line = { kind: "linear", points: [[0, 0], [1, 0]] };
  const a = new Animation({ channels: { "\uD800": [1, 2], "x\uD800": [5, 6], "\uDC00z": [3, 4] }, path: line, duration: 1 });
  assert.deepEqual(Object.keys(a.channelsAt(0.5)), ["\uFFFD", "x\uFFFD", "\uFFFDz"]);
  // Names that read the same are one name given twice.
  assert.match(thrown(() => new Animation({ channels: { "\uD800": [1, 2], "\uDC00": [3, 4] }, path: line, duration: 1 })), /^channels\.\uFFFD: a channel of this name is given twice$/);
  a.free();
  assert.match(thrown(() => new Animation({ channels: { "a\uDBFF": [1, 2] }, path: { kind: "\uDC00linear", points: [[0, 0], [1, 0]] }, duration: 1 })), /^path\.kind: unknown variant `\uFFFDlinear`/);
  works();
});

test("review 25: the view arena stays within twice the largest view there can be (7 MiB)", () => {
  // One view of 2^16 − 1 states, then one of 2^16: the arena doubled past the limit, and
  // the buffers came to three times the largest view.
  const a = new Animation({ path: { kind: "linear", points: [[0, 0, 0], [10, 0, 5]] }, duration: 2, orient: "path" });
  const before = memory();
  for (const n of [(1 << 16) - 1, 1 << 16, 1 << 15, 1 << 16]) assert.equal(a.statesView(new Float64Array(n)).length, 7 * n);
  // 7 MiB of views at most, 0.5 MiB for each of the two largest copies of the times read
  // in, and the allocator's rounding to 64 KiB pages (measured: 8.19 MiB; 11.63 before).
  const grew = memory() - before;
  assert.ok(grew <= 8 * 2 ** 20 + 4 * 65536, `wasm memory grew by ${(grew / 2 ** 20).toFixed(2)} MiB`);
  a.free();
});

test("a freed or foreign receiver is a named Error, checked in JS: calls on it cannot wear wasm down", () => {
  const dead = new Curve(PATH);
  dead.free();
  const a = new Animation({ path: PATH, duration: 2 });
  for (let k = 0; k < 5000; k++) {
    assert.match(thrown(() => dead.pointAt(0.5)), /^this: must be a Curve that has not been freed$/);
    assert.match(thrown(() => dead.pointsAtDistances([1])), /^this: must be a Curve that has not been freed$/);
    assert.match(thrown(() => dead.dim), /^this: must be a Curve/);
    dead.free(); // freeing twice does nothing
  }
  assert.match(thrown(() => Curve.prototype.pointAt.call(a, 0.5)), /^this: must be a Curve that has not been freed$/);
  assert.match(thrown(() => Animation.prototype.stateAt.call({ __wbg_ptr: 8 }, 0.5)), /^this: must be an Animation/);
  assert.match(thrown(() => Curve.prototype.free.call(a)), /^this: must be a Curve$/);
  assert.deepEqual([...a.stateAt(0)], [...a.stateAt(0)], "the animation was not freed as a curve");
  a.free();
  works();
});
