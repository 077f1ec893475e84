// The kinds' rules of point counts come from the core (`kindRules()`), and the page reads
// them instead of a table of its own: each rule agrees with what `new Curve` accepts and
// the segments it makes, and scene.js's minKeys and segmentCount follow it.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";
import { KIND_NAMES, countRule, minKeys, segmentCount } from "../../www/js/scene.js";

const SHAPES = [
  { closed: false, clamped: true },
  { closed: true, clamped: true },
  { closed: false, clamped: false },
  { closed: true, clamped: false },
];

/** The rule of kind `k`, shape `s` from the table. */
function rule(table, k, s) {
  const i = 3 * (4 * k + s);
  return { minPoints: table[i], per: table[i + 1], offset: table[i + 2] };
}

/** The curve of `n` points of `kind`, or the error building it. */
function build(kind, n, { closed, clamped }) {
  const points = Array.from({ length: n }, (_, i) => [i * 10, (i % 3) * 7]);
  const spec = { kind, points, closed, clamped };
  if (kind === "hermite") spec.tangents = points.map(() => [1, 0]);
  try {
    const c = new core.Curve(spec);
    const m = c.segmentCount;
    c.free();
    return { m };
  } catch (e) {
    return { error: e.message };
  }
}

test("kindRules() is the rule new Curve applies, for every kind, shape and count", () => {
  const table = core.kindRules();
  assert.ok(table instanceof Float64Array && table.length === 72, `${table}`);
  KIND_NAMES.forEach((kind, k) => {
    SHAPES.forEach((shape, s) => {
      const r = rule(table, k, s);
      for (let n = 0; n <= 13; n++) {
        const fits = n >= r.minPoints && (n + r.offset) % r.per === 0;
        const got = build(kind, n, shape);
        const at = `${kind} ${JSON.stringify(shape)} with ${n} points`;
        if (fits) assert.equal(got.m, (n + r.offset) / r.per, `${at}: ${got.error}`);
        else assert.match(got.error ?? "", /^points: /, `${at}: ${JSON.stringify(got)}`);
      }
      assert.ok(build(kind, r.minPoints, shape).m >= 1, `${kind} builds with its fewest points`);
    });
  });
  // The rules as the README states them.
  assert.deepEqual(rule(table, KIND_NAMES.indexOf("bezier"), 0), { minPoints: 4, per: 3, offset: -1 });
  assert.deepEqual(rule(table, KIND_NAMES.indexOf("bspline"), 0), { minPoints: 2, per: 1, offset: 1 });
  assert.deepEqual(rule(table, KIND_NAMES.indexOf("bspline"), 3), { minPoints: 4, per: 1, offset: 0 });
  assert.deepEqual(rule(table, KIND_NAMES.indexOf("linear"), 1), { minPoints: 3, per: 1, offset: 0 });
});

test("the page's minKeys and segmentCount follow the core's rule", () => {
  for (const kind of KIND_NAMES) {
    for (const { closed, clamped } of SHAPES) {
      const scene = (n) => ({ kind, closed, clamped, keys: Array.from({ length: n }, (_, i) => ({ x: i, y: 0 })) });
      const min = minKeys(scene(0));
      assert.deepEqual(countRule(scene(0)), rule(core.kindRules(), KIND_NAMES.indexOf(kind), (closed ? 1 : 0) + (kind === "bspline" && !clamped ? 2 : 0)));
      // A closed Bézier chain keeps two keys (a lens); every other kind its fewest points.
      if (kind === "bezier") assert.equal(min, 2, `${kind} closed ${closed}`);
      else assert.equal(min, countRule(scene(0)).minPoints, `${kind} closed ${closed} clamped ${clamped}`);
      for (let n = min; n <= 8; n++) {
        const points = kind === "bezier" ? (closed ? 3 * n : 3 * n - 2) : n;
        assert.equal(segmentCount(scene(n)), build(kind, points, { closed, clamped }).m, `${kind} with ${n} keys`);
      }
    }
  }
  // The page's old table let a closed unclamped B-spline drop to 3 keys, which the core refuses.
  assert.equal(minKeys({ kind: "bspline", closed: true, clamped: false, keys: [] }), 4);
});
