// The JS API of Curve, through the built package, in Node.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";

const { Curve, basisMatrix } = core;
const KEYS = [[0, 0], [100, 50], [200, 0], [300, 80]];

test("a linear curve answers pointAt and sample with the fixed semantics", () => {
  const c = new Curve({ kind: "linear", points: KEYS });
  assert.equal(c.dim, 2);
  assert.equal(c.segmentCount, 3);
  assert.equal(c.closed, false);
  assert.equal(c.kind, "linear");
  assert.ok(c.pointAt(0.5) instanceof Float64Array);
  assert.deepEqual([...c.pointAt(0.5)], [150, 25]);
  assert.deepEqual([...c.pointAt(-1)], [0, 0]);
  assert.deepEqual([...c.pointAt(2)], [300, 80]);
  const s = c.sample(4);
  assert.ok(s instanceof Float64Array);
  assert.deepEqual([...s], KEYS.flat());
  c.free();
});

test("closed catmull-rom wraps u and returns to its first key", () => {
  const c = new Curve({ kind: "catmull-rom", points: KEYS, closed: true });
  assert.equal(c.segmentCount, 4);
  const a = c.pointAt(0.3), b = c.pointAt(1.3), d = c.pointAt(-0.7);
  for (let i = 0; i < 2; i++) {
    assert.ok(Math.abs(a[i] - b[i]) < 1e-9 && Math.abs(a[i] - d[i]) < 1e-9);
  }
  const s = c.sample(9);
  assert.deepEqual([...s.slice(0, 2)], [0, 0]);
  assert.deepEqual([...s.slice(16, 18)], [0, 0]);
  // Each key is passed at u = i/4, with tangent (C[i+1] − C[i−1]) / 2.
  for (let i = 0; i < 4; i++) assert.deepEqual([...c.pointAt(i / 4)], KEYS[i]);
  const tan = c.derivativeAt(0.25, 1);
  assert.deepEqual([...tan], [(200 - 0) / 2, (0 - 0) / 2]);
});

test("open catmull-rom uses the phantom-point end tangents", () => {
  const c = new Curve({ kind: "catmull-rom", points: KEYS });
  assert.deepEqual([...c.derivativeAt(0, 1)], [100, 50]);
  assert.deepEqual([...c.derivativeAt(1, 1)], [100, 80]);
});

test("basisMatrix and blend expose T·M", () => {
  const { blend } = core;
  assert.deepEqual(basisMatrix("bezier"), [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]);
  assert.deepEqual(basisMatrix("hermite")[0], [2, -2, 1, 1]);
  assert.deepEqual(basisMatrix("catmull-rom")[3], [0, 1, 0, 0]);
  const w = blend("bspline", 0);
  assert.deepEqual([...w].map((x) => +x.toFixed(12)), [1 / 6, 2 / 3, 1 / 6, 0].map((x) => +x.toFixed(12)));
  const b = blend("bezier", 0.5);
  assert.deepEqual([...b], [0.125, 0.375, 0.375, 0.125]);
  assert.throws(() => blend("spiral", 0.5), /kind: must be one of/);
  assert.throws(() => blend("bezier", NaN), /t: must be a finite number/);
});

test("toBezier, deCasteljau and split agree with pointAt", () => {
  const c = new Curve({ kind: "bspline", points: KEYS, closed: true });
  const v = c.toBezier();
  assert.equal(v.length, (3 * c.segmentCount + 1) * 2);
  const levels = c.deCasteljau(0.3);
  assert.deepEqual(levels.map((l) => l.length), [8, 6, 4, 2]);
  const q = c.pointAt(0.3);
  assert.ok(Math.hypot(levels[3][0] - q[0], levels[3][1] - q[1]) < 1e-9);
  const [a, b] = c.split(0.3);
  assert.deepEqual([...a.slice(6, 8)], [...levels[3]]);
  assert.deepEqual([...b.slice(0, 2)], [...levels[3]]);
  // Segment 1 covers u ∈ [0.25, 0.5]; its Bézier points are v[6..14].
  assert.deepEqual([...levels[0]], [...v.slice(6, 14)]);
});

test("continuity reports every joint and the seam", () => {
  const open = new Curve({ kind: "catmull-rom", points: KEYS }).continuity();
  assert.deepEqual(open.map((j) => j.joint), [1, 2]);
  assert.ok(open.every((j) => j.class === "C1"));
  const closed = new Curve({ kind: "natural", points: KEYS, closed: true }).continuity();
  assert.deepEqual(closed.map((j) => j.joint), [0, 1, 2, 3]);
  assert.ok(closed.every((j) => j.class === "C2" && j.position === 0));
  const centripetal = new Curve({ kind: "catmull-rom", points: KEYS, alpha: 0.5 }).continuity();
  // Joint 1 has equal knot intervals on both sides (|C1 − C0| = |C2 − C1|), so it is C1;
  // joint 2 does not, so the tangent lengths jump: G1.
  assert.deepEqual(centripetal.map((j) => j.class), ["C1", "G1"]);
  assert.ok(centripetal[1].first > 1);
});

test("nearest picks the closest curve point", () => {
  const c = new Curve({ kind: "linear", points: [[0, 0], [100, 0]] });
  const { u, distance } = c.nearest([25, 7]);
  assert.ok(Math.abs(u - 0.25) < 1e-12);
  assert.ok(Math.abs(distance - 7) < 1e-12);
  assert.throws(() => c.nearest([1, 2, 3]), /point: must have 2 coordinates/);
  assert.throws(() => c.nearest([1, NaN]), /point\[1\]: must be a finite number/);
});

test("issue 15, defect 7: nearest is exact on the reported cubics, through the JS API", () => {
  // The reported misses, with the least distances computed exactly (rational control points;
  // the f64 ones are within 7.1e-15 of them, which moves the distance by as much).
  const cases = [
    [[[0, 0], [0, 0], [50, 70], [100, 100]], [0.1, 0.15], 0.02658462191547587, 0.006249246886865606],
    [[[0, 0], [200 / 3, 200 / 3], [205 / 3, 200 / 3], [5, 0]], [51, 49], 0.5640589690379806, 0.2915437325849137],
  ];
  for (const [points, p, u, d] of cases) {
    const c = new Curve({ kind: "bezier", points });
    const r = c.nearest(p);
    assert.ok(Math.abs(r.distance - d) <= 1e-12, `${points}: ${r.distance} vs ${d}`);
    assert.ok(Math.abs(r.u - u) <= 1e-7, `${points}: u ${r.u} vs ${u}`);
    // 100,001 points on the curve: each at distance 0 within the stated bound,
    // d² ≤ 2⁻³⁸ S² (S ≤ the control polygon's box diagonal, 142 here) plus the rounding of p.
    const bound = Math.sqrt(2 ** -38) * 142 + 8 * Number.EPSILON * 142;
    const on = c.sample(100_001);
    let worst = 0;
    for (let k = 0; k < on.length; k += 2) worst = Math.max(worst, c.nearest(on.subarray(k, k + 2)).distance);
    assert.ok(worst <= bound, `${points}: a point on the curve at ${worst} > ${bound}`);
    c.free();
  }
  // Catmull-Rom with tension 1: zero speed at every key.
  const cr = new Curve({ kind: "catmull-rom", points: KEYS, tension: 1 });
  for (const k of KEYS) assert.ok(cr.nearest(k).distance <= 1e-12, `key ${k}`);
  cr.free();
});

test("building and freeing 100,000 Curves keeps wasm memory bounded", async () => {
  const { wasm } = await import("./core.mjs");
  const spec = { kind: "natural", points: KEYS, closed: true };
  const warm = () => {
    for (let i = 0; i < 1000; i++) {
      const c = new Curve(spec);
      c.length(); // builds and keeps the arc-length table too
      c.free();
    }
  };
  warm();
  const before = wasm.memory.buffer.byteLength;
  for (let k = 0; k < 100; k++) warm();
  const after = wasm.memory.buffer.byteLength;
  console.log(`wasm memory: ${before} bytes before, ${after} after 100,000 Curves`);
  assert.ok(after <= before + 64 * 1024, `memory grew from ${before} to ${after}`);
});

test("curvature: signed value, vector and comb", () => {
  // (t, t²) as a Hermite segment: κ(t) = 2 / (1 + 4t²)^{3/2}, turning counter-clockwise.
  const c = new Curve({ kind: "hermite", points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] });
  for (const t of [0, 0.25, 0.5, 1]) {
    const exact = 2 / (1 + 4 * t * t) ** 1.5;
    assert.ok(Math.abs(c.curvatureAt(t) - exact) < 1e-12);
    const [kx, ky] = c.curvatureVectorAt(t);
    assert.ok(Math.abs(Math.hypot(kx, ky) - exact) < 1e-12 && ky > 0);
  }
  const comb = c.curvatureComb(5);
  assert.equal(comb.length, 5 * 4);
  assert.deepEqual([...comb.slice(0, 2)], [0, 0]);
  assert.ok(Math.abs(comb[3] - 2) < 1e-12, "at t = 0 the curvature vector is (0, 2)");
  assert.throws(() => c.curvatureComb(1), /^Error: count: must be an integer/);
});

test("points may be typed arrays, alone or mixed with arrays, with the same curve", () => {
  const plain = new Curve({ kind: "catmull-rom", points: [[0, 0], [1, 2], [3, 1], [4, 4]] });
  const typed = new Curve({ kind: "catmull-rom", points: [new Float64Array([0, 0]), new Float32Array([1, 2]), [3, 1], new Int16Array([4, 4])] });
  assert.deepEqual([...typed.sample(9)], [...plain.sample(9)]);
  assert.throws(() => new Curve({ kind: "linear", points: [new BigInt64Array(2), [1, 2]] }), /^Error: points\[0\]\[0\]: invalid type: bigint/);
  assert.throws(() => new Curve({ kind: "linear", points: [new DataView(new ArrayBuffer(16)), [1, 2]] }), /^Error: points\[0\]: invalid type: an object/);
  plain.free();
  typed.free();
});

test("segmentBasis: T · M · G of every segment of every kind is the curve, with the basis it has", () => {
  const pts = [[0, 0], [100, 60], [220, 40], [300, 160], [180, 260], [60, 200]];
  const cases = [
    [{ kind: "linear", points: pts }, "linear"],
    [{ kind: "hermite", points: pts, tangents: pts.map(([x, y]) => [y - 50, 40 - x / 3]) }, "hermite"],
    [{ kind: "bezier", points: pts.concat([[20, 90]]) }, "bezier"],
    [{ kind: "bspline", points: pts }, "bspline"],
    [{ kind: "bspline", points: pts, clamped: false }, "bspline"],
    [{ kind: "catmull-rom", points: pts, alpha: 0 }, "cardinal"],
    [{ kind: "catmull-rom", points: pts, alpha: 0.5, closed: true }, "hermite"],
    [{ kind: "catmull-rom", points: pts, alpha: 1, tension: 0.4 }, "hermite"],
    [{ kind: "natural", points: pts }, "hermite"],
  ];
  for (const [spec, basis] of cases) {
    const c = new Curve(spec);
    const m = c.segmentCount;
    for (let i = 0; i < m; i++) {
      const s = c.segmentBasis(i, 0.5);
      assert.equal(s.basis, basis, `${spec.kind}: segment ${i}'s basis`);
      assert.equal(s.rows.length, 4);
      assert.equal(s.geometry.length, 8);
      if (basis !== "hermite" && basis !== "linear" && basis !== "cardinal") assert.deepEqual(s.matrix, basisMatrix(basis === "bspline" ? "bspline" : "bezier"));
      for (const t of [0, 0.25, 0.6, 1]) {
        // The product, formed here independently of the core, against its own answers.
        const at = c.segmentBasis(i, t);
        const T = [t * t * t, t * t, t, 1];
        assert.deepEqual([...at.T], T);
        const B = [0, 1, 2, 3].map((j) => T.reduce((acc, tk, k) => acc + tk * s.matrix[k][j], 0));
        B.forEach((b, j) => assert.ok(Math.abs(b - at.blend[j]) < 1e-15, `B(${t})[${j}]`));
        const q = [0, 1].map((d) => B.reduce((acc, b, j) => acc + b * s.geometry[2 * j + d], 0));
        const want = c.pointAt((i + t) / m);
        for (const d of [0, 1]) {
          assert.ok(Math.abs(q[d] - want[d]) < 1e-9, `${spec.kind} α=${spec.alpha}: T·M·G at segment ${i}, t ${t}: ${q} vs ${[...want]}`);
          assert.ok(Math.abs(at.point[d] - want[d]) < 1e-9, `${spec.kind}: point at segment ${i}, t ${t}`);
        }
      }
    }
    // A clamped B-spline's first segment repeats its first point in G.
    if (spec.kind === "bspline" && spec.clamped !== false) {
      const g = c.segmentBasis(0, 0).geometry;
      assert.deepEqual([...g.slice(0, 6)], [0, 0, 0, 0, 0, 0]);
    }
    assert.throws(() => c.segmentBasis(m, 0), new RegExp(`^Error: segment: must be an integer in \\[0, ${m - 1}\\]`));
    assert.throws(() => c.segmentBasis("1", 0), /^Error: segment: /);
    assert.throws(() => c.segmentBasis(0, 1.5), /^Error: t: must be in \[0, 1\], got 1\.5/);
    c.free();
  }
});
