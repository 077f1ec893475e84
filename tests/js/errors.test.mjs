// Bad input at the JS boundary: each case throws an Error whose message names the field
// or argument, and the module keeps working afterwards.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";

const { Curve, Animation, basisMatrix, blend, sampleEase } = core;
const KEYS = [[0, 0], [100, 50], [200, 0], [300, 80]];
const PATH = { kind: "catmull-rom", points: KEYS };
const curve = () => new Curve(PATH);
const anim = (extra) => new Animation({ path: PATH, duration: 2, ...extra });

/** [what, thunk, message pattern] */
const CASES = [
  // Spec objects of the wrong type or shape.
  ["spec not an object", () => new Curve(5), /^spec: invalid type/],
  ["spec null", () => new Curve(null), /^spec: invalid type/],
  ["spec missing", () => new Curve(), /^spec: must be given, got undefined$/],
  ["spec an array", () => new Curve([1, 2]), /^spec: invalid type/],
  ["kind missing", () => new Curve({ points: KEYS }), /^spec: missing field `kind`/],
  ["points missing", () => new Curve({ kind: "linear" }), /^points: linear needs at least 2 points, got 0/],
  ["unknown kind", () => new Curve({ kind: "spiral", points: KEYS }), /^kind: unknown variant `spiral`/],
  ["kind of the wrong type", () => new Curve({ kind: 3, points: KEYS }), /^kind: invalid type/],
  ["unknown field", () => new Curve({ ...PATH, colour: "red" }), /^spec: unknown field `colour`/],
  ["unknown field, astral name", () => new Curve({ ...PATH, "é😀k": 1 }), /^spec: unknown field `é😀k`, expected/],
  ["unknown field, lone surrogate", () => new Curve({ ...PATH, "a\ud800b": 1 }), /^spec: unknown field `a\ufffdb`, expected/],
  ["unknown kind, astral", () => new Curve({ kind: "😀", points: KEYS }), /^kind: unknown variant `😀`/],
  ["points that contain themselves", () => { const p = [[0, 0]]; p.push(p, p); return new Curve({ kind: "linear", points: p }); }, /^points\[1\]/],
  ["a spec that contains itself", () => { const s = { kind: "linear" }; s.points = [s, s]; return new Curve(s); }, /^spec: too large to read: more than 8388608 characters of names and keys$/],
  ["shared arrays nested 40 deep", () => { let a = [1]; for (let i = 0; i < 40; i++) a = [a, a]; return new Curve({ kind: "linear", points: a }); }, /^points\[0\]/],
  ["points not an array", () => new Curve({ kind: "linear", points: "abc" }), /^points: invalid type/],
  ["a point not an array", () => new Curve({ kind: "linear", points: [5, 6] }), /^points\[0\]: invalid type/],
  ["a coordinate a string", () => new Curve({ kind: "linear", points: [[0, 0], [1, "a"]] }), /^points\[1\]\[1\]: invalid type/],
  ["closed not a boolean", () => new Curve({ ...PATH, closed: "yes" }), /^closed: invalid type/],
  ["alpha a string", () => new Curve({ ...PATH, alpha: "half" }), /^alpha: invalid type/],
  // Values that break a rule.
  ["mixed dimensions", () => new Curve({ kind: "linear", points: [[0, 0], [1, 2, 3]] }), /^points\[1\]: must have 2 coordinates/],
  ["1D points", () => new Curve({ kind: "linear", points: [[0], [1]] }), /^points\[0\]: must have 2 or 3 coordinates/],
  ["4D points", () => new Curve({ kind: "linear", points: [[0, 0, 0, 0], [1, 1, 1, 1]] }), /^points\[0\]: must have 2 or 3/],
  ["NaN coordinate", () => new Curve({ kind: "linear", points: [[0, 0], [1, NaN]] }), /^points\[1\]\[1\]: must be a finite number, got NaN/],
  ["infinite coordinate", () => new Curve({ kind: "linear", points: [[0, 0], [Infinity, 1]] }), /^points\[1\]\[0\]: must be a finite number/],
  ["huge coordinate", () => new Curve({ kind: "linear", points: [[0, 0], [1e308, 1]] }), /^points\[1\]\[0\]: must be within/],
  ["no points", () => new Curve({ kind: "natural", points: [] }), /^points: natural needs at least 2 points, got 0/],
  ["one point", () => new Curve({ kind: "linear", points: [[0, 0]] }), /^points: linear needs at least 2 points, got 1/],
  ["bezier 5 points", () => new Curve({ kind: "bezier", points: [...KEYS, [1, 1]] }), /^points: bezier needs 3m \+ 1 points/],
  ["closed with 2", () => new Curve({ kind: "linear", points: KEYS.slice(0, 2), closed: true }), /^points: a closed curve needs at least 3 points/],
  ["plain bspline with 3", () => new Curve({ kind: "bspline", clamped: false, points: KEYS.slice(0, 3) }), /^points: an unclamped bspline needs at least 4/],
  ["hermite without tangents", () => new Curve({ kind: "hermite", points: KEYS }), /^tangents: hermite needs one tangent per point/],
  ["hermite tangent count", () => new Curve({ kind: "hermite", points: KEYS, tangents: [[1, 0]] }), /^tangents: must have one tangent per point \(4\), got 1/],
  ["hermite NaN tangent", () => new Curve({ kind: "hermite", points: KEYS, tangents: KEYS.map(() => [NaN, 0]) }), /^tangents\[0\]\[0\]: must be a finite/],
  ["alpha out of range", () => new Curve({ ...PATH, alpha: 2 }), /^alpha: must be in \[0, 1\], got 2/],
  ["tension NaN", () => new Curve({ ...PATH, tension: NaN }), /^tension: must be a finite number/],
  // Number arguments.
  ["pointAt NaN", () => curve().pointAt(NaN), /^u: must be a finite number, got NaN/],
  ["pointAt Infinity", () => curve().pointAt(Infinity), /^u: must be a finite number/],
  ["pointAt a string", () => curve().pointAt("x"), /^u: must be a number, got string$/],
  ["derivativeAt order 3", () => curve().derivativeAt(0.5, 3), /^order: must be an integer in \[1, 2\], got 3/],
  ["derivativeAt order 1.5", () => curve().derivativeAt(0.5, 1.5), /^order: must be an integer/],
  ["sample 1", () => curve().sample(1), /^count: must be an integer in \[2, 4194304\], got 1/],
  ["sample 2.5", () => curve().sample(2.5), /^count: must be an integer in \[2, 4194304\], got 2.5/],
  ["sample -1", () => curve().sample(-1), /^count: must be an integer in \[2, 4194304\], got -1/],
  ["sample 2^32", () => curve().sample(2 ** 32), /^count: must be an integer in \[2, 4194304\]/],
  ["sample NaN", () => curve().sample(NaN), /^count: must be an integer/],
  ["sampleEvenly 0", () => curve().sampleEvenly(0), /^count: must be an integer/],
  ["flatten epsilon 0", () => curve().flatten(0), /^epsilon: must be a finite number > 0, got 0/],
  ["flatten epsilon -1", () => curve().flatten(-1), /^epsilon: must be a finite number > 0/],
  ["flatten epsilon tiny", () => curve().flatten(1e-300), /^epsilon: too small for this curve/],
  ["flattenTolerance NaN", () => curve().flattenTolerance(NaN), /^tolerance: must be a finite number > 0/],
  ["flattenTolerance too small", () => curve().flattenTolerance(1e-12), /^tolerance: must be at least 1e-10 of the curve's size/],
  ["nearest wrong dimension", () => curve().nearest([1, 2, 3]), /^point: must have 2 coordinates, got 3/],
  ["nearest NaN", () => curve().nearest([1, NaN]), /^point\[1\]: must be a finite number/],
  ["uAtDistance NaN", () => curve().uAtDistance(NaN), /^s: must be a finite number/],
  ["basisMatrix unknown", () => basisMatrix("spline"), /^kind: must be one of/],
  ["blend t NaN", () => blend("bezier", NaN), /^t: must be a finite number/],
  // Animation specs.
  ["animation not an object", () => new Animation("x"), /^spec: invalid type/],
  ["animation unknown field", () => anim({ fps: 12 }), /^spec: unknown field `fps`/],
  ["animation path unknown field", () => new Animation({ path: { ...PATH, wiggle: 1 }, duration: 1 }), /^path: unknown field `wiggle`/],
  ["animation path broken", () => new Animation({ path: { kind: "linear", points: [[0, 0]] }, duration: 1 }), /^path\.points: linear needs at least 2/],
  ["duration missing", () => new Animation({ path: PATH }), /^spec: missing field `duration`/],
  ["duration 0", () => anim({ duration: 0 }), /^duration: must be > 0, got 0/],
  ["duration negative", () => anim({ duration: -3 }), /^duration: must be > 0/],
  ["duration NaN", () => anim({ duration: NaN }), /^duration: must be a finite number/],
  ["keyTimes not increasing", () => anim({ keyTimes: [0, 1, 0.5, 2] }), /^keyTimes\[2\]: must be strictly increasing/],
  ["keyTimes wrong count", () => anim({ keyTimes: [0, 2] }), /^keyTimes: must have one time per key \(4\), got 2/],
  ["keyTimes not ending at duration", () => anim({ keyTimes: [0, 1, 1.5, 3] }), /^keyTimes\[3\]: must equal duration/],
  ["speed unknown", () => anim({ speed: "warp" }), /^speed: unknown variant `warp`/],
  ["loop unknown", () => anim({ loop: "forever" }), /^loop: unknown variant `forever`/],
  ["orient unknown", () => anim({ orient: "up" }), /^orient: unknown variant `up`/],
  ["ease unknown", () => anim({ ease: "wobble" }), /^ease: unknown ease "wobble"/],
  ["ease steps 0", () => anim({ ease: { steps: 0 } }), /^ease: steps: must be an integer in \[1, /],
  ["ease cubicBezier x out of range", () => anim({ ease: { cubicBezier: [2, 0, 0.5, 1] } }), /^ease: cubicBezier\[0\]: must be in \[0, 1\]/],
  ["ease an array", () => anim({ ease: [1, 2] }), /^ease: an ease is a name or an object/],
  ["rotations wrong count", () => anim({ rotations: [0, 1] }), /^rotations: must have one rotation per point \(4\), got 2/],
  ["rotations NaN", () => anim({ rotations: [0, NaN, 0, 0] }), /^rotations\[1\]: must be a finite number/],
  ["quaternion not unit", () => new Animation({ path: { kind: "linear", points: [[0, 0, 0], [1, 0, 0]] }, duration: 1, rotations: [[0, 0, 0, 2], [0, 0, 0, 1]] }), /^rotations\[0\]: must be a unit quaternion/],
  ["quaternion NaN", () => new Animation({ path: { kind: "linear", points: [[0, 0, 0], [1, 0, 0]] }, duration: 1, rotations: [[0, 0, NaN, 1], [0, 0, 0, 1]] }), /^rotations\[0\]\[2\]: must be a finite number/],
  ["channel wrong count", () => anim({ channels: { scale: [1, 2] } }), /^channels\.scale: must have one value per point \(4\), got 2/],
  ["channel mixed", () => anim({ channels: { c: [1, [1, 2], 3, 4] } }), /^channels\.c\[1\]: must be like channels\.c\[0\]/],
  ["channel a string", () => anim({ channels: { c: ["a", 1, 2, 3] } }), /^channels\.c\[0\]: invalid type/],
  ["positionAt NaN", () => anim().positionAt(NaN), /^t: must be a finite number/],
  ["sampleStates NaN", () => anim().sampleStates(new Float64Array([0, NaN])), /^times\[1\]: must be a finite number/],
  ["inbetweens 0 fps", () => anim().inbetweens(0), /^fps: must be a finite number > 0/],
  ["inbetweens huge fps", () => anim().inbetweens(1e9), /^fps: too high for this duration/],
  ["sampleEase count 1", () => sampleEase("linear", 1), /^count: must be an integer/],
];

test(`${CASES.length} bad inputs each throw an Error that names the field`, () => {
  assert.ok(CASES.length >= 40);
  for (const [what, f, pattern] of CASES) {
    let error;
    try {
      f();
    } catch (e) {
      error = e;
    }
    assert.ok(error instanceof Error, `${what}: threw ${error}`);
    assert.match(error.message, pattern, `${what}`);
    // The module still works.
    const ok = new Curve({ kind: "linear", points: [[0, 0], [10, 0]] });
    assert.deepEqual([...ok.pointAt(0.5)], [5, 0]);
    ok.free();
  }
});
