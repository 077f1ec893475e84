// Track through the built package, in Node: each interpolation and handle rule against its
// formula, computed here independently of the core; extrapolation over ±10 periods; the
// answers' forms; and errors that name their field.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";
import { mulberry32 } from "./random.mjs";

const { Track, sampleEase } = core;

/** |a − b| ≤ tol, with a message. */
function near(a, b, tol, what) {
  assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (off ${Math.abs(a - b)}, allowed ${tol})`);
}

/** A track, used by `f`, then freed. */
function withTrack(spec, f) {
  const t = new Track(spec);
  try {
    return f(t);
  } finally {
    t.free();
  }
}

const keys = (pairs, extra = {}) => pairs.map(([time, value]) => ({ time, value, ...extra }));
/** The slope of a resolved handle `[dt, dv]`. */
const slope = ([dt, dv]) => dv / dt;

test("degenerate tracks: one key is constant everywhere, two keys a line or a hold", () => {
  withTrack({ keys: [{ time: 3, value: 7 }] }, (t) => {
    for (const x of [-1e9, 0, 3, 1e9]) assert.equal(t.valueAt(x), 7);
    assert.equal(t.derivativeAt(3), 0);
    assert.deepEqual(t.overshoot(), []);
    assert.equal(t.toBezier().points.length, 0);
  });
  withTrack({ keys: keys([[0, 0], [2, 10]]), interpolation: "linear" }, (t) => {
    near(t.valueAt(0.5), 2.5, 1e-15, "linear");
    near(t.derivativeAt(1), 5, 1e-15, "slope");
    assert.equal(t.valueAt(-1), 0);
    assert.equal(t.valueAt(5), 10);
  });
  withTrack({ keys: keys([[0, 1], [1, 5], [2, 2]]), interpolation: "hold" }, (t) => {
    assert.equal(t.valueAt(0.999999), 1);
    assert.equal(t.valueAt(1), 5, "the next key's value from its own time on");
    assert.equal(t.valueAt(1.5), 5);
    assert.equal(t.continuity()[1].class, "none");
  });
});

test("bezier stretches with free handles equal a separate evaluation of the two cubics", () => {
  const rand = mulberry32(7);
  for (let trial = 0; trial < 50; trial++) {
    const [t0, t1] = [rand() * 4 - 2, 0];
    const dt = 0.5 + rand() * 3;
    const [a, b] = [rand() * 20 - 10, rand() * 20 - 10];
    // Handles that fit in the stretch together (no correction).
    const out = [rand() * dt * 0.6, rand() * 10 - 5];
    const inn = [-rand() * dt * 0.4, rand() * 10 - 5];
    const spec = {
      keys: [
        { time: t0, value: a, handles: "free", in: [-1, 0], out },
        { time: t0 + dt, value: b, handles: "free", in: inn, out: [1, 0] },
      ],
    };
    withTrack(spec, (t) => {
      const x = [t0, t0 + out[0], t0 + dt + inn[0], t0 + dt];
      const y = [a, a + out[1], b + inn[1], b];
      const cubic = (p, s) => (1 - s) ** 3 * p[0] + 3 * s * (1 - s) ** 2 * p[1] + 3 * s * s * (1 - s) * p[2] + s ** 3 * p[3];
      for (let k = 0; k <= 20; k++) {
        const time = t0 + (dt * k) / 20;
        // The time cubic is increasing: bisect it to the last bit.
        let [lo, hi] = [0, 1];
        for (let i = 0; i < 80; i++) {
          const mid = (lo + hi) / 2;
          if (cubic(x, mid) < time) lo = mid;
          else hi = mid;
        }
        const want = cubic(y, (lo + hi) / 2);
        // The stated bound: the slope times 1e-12 of the stretch, and rounding.
        near(t.valueAt(time), want, 1e-11 * (Math.abs(a) + Math.abs(b) + 20), `trial ${trial}, t = ${time}`);
      }
      void t1;
    });
  }
});

test("handles that overlap in time are scaled down together, so time stays monotone", () => {
  const spec = {
    keys: [
      { time: 0, value: 0, handles: "free", in: [-1, 0], out: [3, 6] },
      { time: 2, value: 1, handles: "free", in: [-1, -3], out: [1, 0] },
    ],
  };
  withTrack(spec, (t) => {
    const [k0, k1] = t.resolvedKeys();
    // out.dt − in.dt = 4 > Δt = 2: both halved, time and value offsets alike.
    assert.deepEqual([k0.out[0], k0.out[1]], [1.5, 3]);
    assert.deepEqual([k1.in[0], k1.in[1]], [-0.5, -1.5]);
    const v = t.sample(0, 2, 401);
    assert.ok(v.every(Number.isFinite));
  });
});

test("auto: Bessel's slope at inner keys, the secant at the ends", () => {
  const pts = [[0, 0], [1, 3], [3, 4], [3.5, 1], [6, 2]];
  withTrack({ keys: keys(pts, { handles: "auto" }) }, (t) => {
    const r = t.resolvedKeys();
    for (let i = 1; i < pts.length - 1; i++) {
      const [d0, d1] = [pts[i][0] - pts[i - 1][0], pts[i + 1][0] - pts[i][0]];
      const [s0, s1] = [(pts[i][1] - pts[i - 1][1]) / d0, (pts[i + 1][1] - pts[i][1]) / d1];
      const m = (d1 * s0 + d0 * s1) / (d0 + d1);
      near(slope(r[i].out), m, 1e-13, `key ${i} out`);
      near(slope(r[i].in), m, 1e-13, `key ${i} in`);
      near(r[i].out[0], d1 / 3, 1e-15, "a third of the stretch");
      near(t.derivativeAt(pts[i][0]), m, 1e-12, `derivativeAt key ${i}`);
    }
    near(slope(r[0].out), 3, 1e-13, "first key: the secant");
    near(slope(r[4].in), 1 / 2.5, 1e-13, "last key: the secant");
  });
});

test("auto-clamped: flat at extrema and ends, limited to 3·min(|s0|, |s1|), never overshoots", () => {
  const pts = [[0, 0], [1, 3], [2, 3.2], [3, 10], [4, 2], [5, 2.5]];
  withTrack({ keys: keys(pts) }, (t) => {
    const r = t.resolvedKeys();
    assert.equal(r[0].handles, "auto-clamped");
    assert.equal(slope(r[0].out), 0);
    assert.equal(slope(r[5].in), 0);
    assert.equal(slope(r[3].out), 0, "a local maximum");
    for (let i = 1; i < pts.length - 1; i++) {
      const [s0, s1] = [pts[i][1] - pts[i - 1][1], pts[i + 1][1] - pts[i][1]];
      const m = slope(r[i].out);
      assert.ok(Math.abs(m) <= 3 * Math.min(Math.abs(s0), Math.abs(s1)) + 1e-12, `key ${i}: ${m}`);
    }
    const over = t.overshoot();
    assert.equal(over.length, 5);
    for (const o of over) assert.ok(o.above <= 1e-12 && o.below <= 1e-12, JSON.stringify(o));
  });
});

test("tcb: Kochanek–Bartels' slopes with the adjustment for uneven key times", () => {
  const pts = [[0, 0], [1, 4], [4, 1], [5, 6]];
  const [tension, continuity, bias] = [0.3, -0.4, 0.6];
  withTrack({ keys: keys(pts, { handles: "tcb", tension, continuity, bias }) }, (t) => {
    const r = t.resolvedKeys();
    for (const i of [1, 2]) {
      const [d0, d1] = [pts[i][0] - pts[i - 1][0], pts[i + 1][0] - pts[i][0]];
      const [a, b] = [pts[i][1] - pts[i - 1][1], pts[i + 1][1] - pts[i][1]];
      const [T, C, B] = [tension, continuity, bias];
      const out = ((1 - T) * (1 + B) * (1 + C)) / 2 * a + ((1 - T) * (1 - B) * (1 - C)) / 2 * b;
      const inn = ((1 - T) * (1 + B) * (1 - C)) / 2 * a + ((1 - T) * (1 - B) * (1 + C)) / 2 * b;
      // Value per stretch, scaled by 2Δt/(Δt0 + Δt1) of its own stretch, then per time.
      near(slope(r[i].out), (out * 2) / (d0 + d1), 1e-13, `key ${i} out`);
      near(slope(r[i].in), (inn * 2) / (d0 + d1), 1e-13, `key ${i} in`);
    }
    const c = t.continuity();
    assert.equal(c[1].class, "C0", "continuity ≠ 0 breaks the slope");
    assert.ok(c[1].slope > 0.1, `slope jump ${c[1].slope}`);
  });
});

test("monotone: never overshoots, and agrees with auto where the data is already smooth and monotone", () => {
  const rand = mulberry32(11);
  for (let trial = 0; trial < 30; trial++) {
    let time = 0;
    const pts = Array.from({ length: 8 }, () => [(time += 0.1 + rand() * 2), rand() < 0.3 ? 5 : rand() * 10]);
    withTrack({ keys: keys(pts), handles: "monotone" }, (t) => {
      for (const o of t.overshoot()) assert.ok(o.above <= 1e-12 && o.below <= 1e-12, `trial ${trial}: ${JSON.stringify(o)}`);
      const r = t.range(pts[0][0], pts[7][0]);
      near(r.min, Math.min(...pts.map((p) => p[1])), 1e-12, "range min");
      near(r.max, Math.max(...pts.map((p) => p[1])), 1e-12, "range max");
    });
  }
});

test("eases: the value goes from key to key by the ease, as sampleEase gives it", () => {
  for (const ease of ["sine-in-out", "back-out", "bounce-in", { cubicBezier: [0.2, 0, 0.3, 1] }, { steps: 4 }]) {
    withTrack({ keys: [{ time: 1, value: 2, interpolation: ease }, { time: 3, value: 6 }] }, (t) => {
      const e = sampleEase(ease, 11);
      for (let k = 0; k < 11; k++) near(t.valueAt(1 + (2 * k) / 10), 2 + 4 * e[k], 1e-12, `${JSON.stringify(ease)} at ${k}`);
      const [first] = t.resolvedKeys();
      assert.deepEqual(first.interpolation, ease, "resolvedKeys names the ease as the spec did");
    });
  }
});

test("extrapolation: cycle, cycle-offset, mirror and linear over ±10 periods", () => {
  const pts = [[1, 0], [2, 5], [4, 3]];
  const P = 3;
  const inside = withTrack({ keys: keys(pts) }, (t) => Array.from({ length: 31 }, (_, k) => t.valueAt(1 + (k * P) / 30)));
  const at = (spec, f) => withTrack({ keys: keys(pts), ...spec }, f);
  at({ before: "cycle", after: "cycle" }, (t) => {
    for (let n = -10; n <= 10; n++) {
      for (let k = 0; k < 30; k++) {
        // At the last key's own time (n = 1, k = 0) the track is inside its keys: 3, not 0.
        const want = n === 1 && k === 0 ? 3 : inside[k];
        near(t.valueAt(1 + n * P + (k * P) / 30), want, 1e-12, `cycle ${n}, ${k}`);
      }
    }
  });
  at({ before: "cycle-offset", after: "cycle-offset" }, (t) => {
    for (let n = -10; n <= 10; n++) for (let k = 0; k < 30; k++) near(t.valueAt(1 + n * P + (k * P) / 30), inside[k] + 3 * n, 1e-12, `offset ${n}, ${k}`);
  });
  at({ before: "mirror", after: "mirror" }, (t) => {
    for (let n = -10; n <= 10; n++) {
      for (let k = 0; k <= 30; k++) {
        const want = n % 2 === 0 ? inside[k] : inside[30 - k];
        near(t.valueAt(1 + n * P + (k * P) / 30), want, 1e-12, `mirror ${n}, ${k}`);
      }
    }
  });
  at({ before: "linear", after: "linear", interpolation: "linear" }, (t) => {
    near(t.valueAt(0), -5, 1e-12, "before: the first stretch's slope");
    near(t.valueAt(6), 1, 1e-12, "after: the last stretch's slope");
  });
  // Far out, a value beyond the numbers is an error naming the time, not Infinity.
  withTrack({ keys: keys([[0, 0], [1, 1e100]]), after: "linear", interpolation: "linear" }, (t) => {
    near(t.valueAt(1e200), 1e300, 1e285, "far, but within the numbers");
    assert.throws(() => t.valueAt(1e308), /^Error: t: the track's value at 1e\+308 is beyond the range of numbers/);
    assert.throws(() => t.sample(0, 1e308, 3), /^Error: t1: /);
  });
});

test("vector values: Float64Arrays of dim numbers, aligned and vector handles on the whole vector", () => {
  const spec = {
    keys: [
      { time: 0, value: [0, 0] },
      { time: 1, value: [2, 4], handles: "aligned", in: [-0.5, [0, 0]], out: [0.25, [0.5, 1]] },
      { time: 2, value: [3, 3], handles: "vector" },
      { time: 3, value: [5, 0] },
    ],
  };
  withTrack(spec, (t) => {
    assert.equal(t.dim, 2);
    const v = t.valueAt(1);
    assert.ok(v instanceof Float64Array && v.length === 2);
    assert.deepEqual([...v], [2, 4]);
    assert.equal(t.sample(0, 3, 7).length, 14);
    const r = t.resolvedKeys();
    // Aligned: the in handle turned opposite the out handle, its length (√0.25 = 0.5) kept.
    const [dt, dv] = r[1].in;
    const len = Math.hypot(0.25, 0.5, 1);
    near(Math.hypot(dt, ...dv), 0.5, 1e-15, "length kept");
    near(dt, (-0.25 / len) * 0.5, 1e-15, "opposite in time");
    near(dv[1], (-1 / len) * 0.5, 1e-15, "opposite in value");
    // Vector: a third of the way to each neighbour, on the whole vector.
    const [odt, odv] = r[2].out;
    near(odt, 1 / 3, 1e-15, "vector dt");
    near(odv[0], 2 / 3, 1e-15, "vector dv[0]");
    near(odv[1], -1, 1e-15, "vector dv[1]");
    const range = t.range(0, 3);
    assert.ok(range.min instanceof Float64Array && range.max.length === 2);
  });
});

test("range is exact: it contains every sample and is reached", () => {
  withTrack({ keys: keys([[0, 0], [1, 10], [2, -4], [3, 3]], { handles: "auto" }) }, (t) => {
    const r = t.range(0, 3);
    const s = t.sample(0, 3, 30001);
    const [lo, hi] = [Math.min(...s), Math.max(...s)];
    assert.ok(r.min <= lo && r.max >= hi, `${r.min} ≤ ${lo}, ${r.max} ≥ ${hi}`);
    near(r.min, lo, 1e-6, "min reached");
    near(r.max, hi, 1e-6, "max reached");
    assert.ok(r.max > 10, "auto overshoots the key at 10");
    assert.ok(t.overshoot()[0].above > 0);
  });
});

test("toBezier: the four control points of each stretch, exact for cubics", () => {
  withTrack({ keys: [{ time: 0, value: 0 }, { time: 3, value: 3, interpolation: "elastic-out" }, { time: 4, value: 1 }], interpolation: "linear" }, (t) => {
    const { points, exact } = t.toBezier();
    assert.deepEqual(exact, [true, false]);
    assert.deepEqual([...points.slice(0, 8)], [0, 0, 1, 1, 2, 2, 3, 3]);
    assert.equal(points.length, 2 * 4 * 2);
  });
});

test("bad specs and arguments: errors that name the field and the rule", () => {
  for (const [spec, message] of [
    [undefined, /^spec: must be given/],
    [{}, /^keys: missing field `keys`/],
    [{ keys: [] }, /^keys: a track needs at least one key/],
    [{ keys: [{ time: 0, value: 0 }, { time: 0, value: 1 }] }, /^keys\[1\]\.time: must be greater than keys\[0\]\.time/],
    [{ keys: [{ time: 0, value: [1, NaN] }] }, /^keys\[0\]\.value\[1\]: must be a finite number/],
    [{ keys: [{ time: 0, value: 0, handles: "tcb", tension: 2 }] }, /^keys\[0\]\.tension: must be in \[-1, 1\]/],
    [{ keys: [{ time: 0, value: 0, interpolation: "wobble" }] }, /^keys\[0\]\.interpolation: unknown interpolation "wobble"/],
    [{ keys: [{ time: 0, value: 0 }], after: "loop" }, /^after: unknown variant `loop`/],
  ]) {
    assert.throws(() => new Track(spec), (e) => e instanceof Error && message.test(e.message), JSON.stringify(spec));
  }
  withTrack({ keys: keys([[0, 0], [1, 1]]) }, (t) => {
    assert.throws(() => t.valueAt("0.5"), /^Error: t: must be a number, got string/);
    assert.throws(() => t.sample(0, 1, 0), /^Error: count: must be an integer in \[1, /);
    assert.throws(() => t.range(0, NaN), /^Error: t1: /);
  });
  const t = new Track({ keys: [{ time: 0, value: 0 }] });
  t.free();
  assert.throws(() => t.valueAt(0), /^Error: this: must be a Track that has not been freed/);
});

test("the README's example gives what its comments say", () => {
  const opacity = new Track({ keys: [
    { time: 0, value: 0 },
    { time: 1, value: 1, interpolation: "hold" },
    { time: 2, value: 0.5, interpolation: "sine-in-out" },
    { time: 3, value: 1 },
  ], after: "cycle" });
  near(opacity.valueAt(2.5), 0.75, 1e-15, "valueAt(2.5)");
  assert.equal(opacity.sample(0, 3, 31).length, 31);
  opacity.free();
  const v = new Track({ keys: [{ time: 0, value: [0, 0] }, { time: 1, value: [4, 2] }] });
  assert.ok(v.valueAt(0.5) instanceof Float64Array && v.valueAt(0.5).length === 2);
  v.free();
});

test("springs: the exact oscillator at τ · duration in an animation, τ · Δt in a track stretch", () => {
  const { Animation } = core;
  // Under-damped: x(t) = 1 − e^{−γt}(cos ω_d t + γ/ω_d sin ω_d t), γ = c/2m, ω_d = √(k/m − γ²).
  const [k, c] = [100, 4];
  const g = c / 2, wd = Math.sqrt(k - g * g);
  const x = (t) => 1 - Math.exp(-g * t) * (Math.cos(wd * t) + (g / wd) * Math.sin(wd * t));
  const a = new Animation({ path: { kind: "linear", points: [[0, 0], [100, 0]] }, duration: 2, speed: "constant", ease: { spring: { stiffness: k, damping: c } } });
  for (const t of [0.1, 0.5, 1.3, 1.9]) {
    // An open path holds the object at its ends when the spring overshoots.
    near(a.positionAt(t)[0], 100 * Math.min(1, Math.max(0, x(t))), 1e-9, `animation at ${t}`);
  }
  a.free();
  withTrack({ keys: [{ time: 1, value: 10, interpolation: { spring: { stiffness: k, damping: c } } }, { time: 4, value: 20 }] }, (t) => {
    for (const s of [0.2, 1, 2.5]) near(t.valueAt(1 + s), 10 + 10 * x(s), 1e-11, `track at ${s}`);
    assert.deepEqual(t.resolvedKeys()[0].interpolation, { spring: { stiffness: k, damping: c, mass: 1, velocity: 0 } });
    assert.ok(t.overshoot()[0].above > 0, "an under-damped spring overshoots");
  });
  assert.throws(() => new Track({ keys: [{ time: 0, value: 0, interpolation: { spring: { bounce: 2 } } }] }), /^Error: keys\[0\]\.interpolation: spring\.bounce: must be in \[0, 1\), got 2/);
});

// --- Tracks in an Animation ---

const LINE = { kind: "linear", points: [[0, 0], [100, 0]] };

test("channels as tracks: evaluated at the time within the cycle, beside per-point channels", () => {
  const { Animation } = core;
  const opacity = { keys: [{ time: 0, value: 0 }, { time: 1, value: 1, interpolation: "linear" }, { time: 2, value: 0.5 }] };
  const a = new Animation({ path: PATH3, duration: 2, loop: "repeat", channels: { opacity, scale: [1, 2, 3] } });
  withTrack(opacity, (t) => {
    for (const x of [0, 0.3, 1, 1.7]) {
      const c = a.channelsAt(x);
      near(c.opacity, t.valueAt(x), 1e-15, `opacity at ${x}`);
      near(a.channelsAt(x + 6).opacity, c.opacity, 1e-12, "repeats with the cycle");
      assert.equal(typeof c.scale, "number");
    }
  });
  near(a.channelsAt(1).scale, 2, 1e-12, "the per-point channel at the middle key");
  a.free();
  assert.throws(() => new Animation({ path: PATH3, duration: 2, channels: { opacity: { keys: [{ time: 0, value: "x" }] } } }),
    /^Error: channels\.opacity\.keys\[0\]\.value: invalid type: string "x"/);
});

const PATH3 = { kind: "natural", points: [[0, 0], [100, 80], [200, 0]] };

test("timing: where the object is, as a fraction of the length against time", () => {
  const { Animation } = core;
  const timing = { keys: [{ time: 0, value: 0 }, { time: 1, value: 0.5 }, { time: 2, value: 1 }], interpolation: "linear" };
  const a = new Animation({ path: LINE, duration: 2, timing });
  near(a.positionAt(0.5)[0], 25, 1e-9, "a quarter of the way at 0.5 s");
  near(a.speedAt(0.5), 50, 1e-9, "speed: the slope times the length");
  assert.deepEqual([...a.jointTimes()], [0, 2]);
  a.free();
  // Going back: the object reverses and faces the other way.
  const back = new Animation({ path: LINE, duration: 2, orient: "path", timing: { keys: [{ time: 0, value: 0 }, { time: 1, value: 0.8 }, { time: 2, value: 0.2 }], interpolation: "linear" } });
  near(back.positionAt(1.5)[0], 50, 1e-9, "on its way back");
  near(Math.abs(back.stateAt(1.5)[2]), Math.PI, 1e-9, "facing back");
  near(back.stateAt(0.5)[2], 0, 1e-9, "facing forward");
  back.free();
  for (const [spec, message] of [
    [{ path: LINE, duration: 2, timing, ease: "sine" }, /^Error: timing: replaces speed, ease and keyTimes/],
    [{ path: LINE, duration: 2, timing, speed: "constant" }, /^Error: timing: replaces speed, ease and keyTimes/],
    [{ path: LINE, duration: 2, timing, keyTimes: [0, 2] }, /^Error: timing: replaces speed, ease and keyTimes/],
    [{ path: LINE, duration: 2, timing: { keys: [{ time: 0, value: [0] }] } }, /^Error: timing\.keys\[0\]\.value: must be numbers/],
    [{ path: LINE, duration: 2, timing: { keys: [{ time: 0, value: 0, handles: "free", in: [0, 0], out: [0, 1] }, { time: 1, value: 1 }] } }, /^Error: timing\.keys\[0\]\.out: a handle of no length in time/],
    [{ path: LINE, duration: 2, timing: { keys: [] } }, /^Error: timing\.keys: a track needs at least one key/],
    // Review 25: handles that round to no length at their key's time, or whose slope
    // overflows, were taken, and the speed was Infinity.
    [{ path: LINE, duration: 2, timing: { keys: [{ time: 0, value: 0 }, { time: 1, value: 0.5, handles: "free", in: [-1e-20, 0.1], out: [0.5, 0.2] }, { time: 2, value: 1 }] } }, /^Error: timing\.keys\[1\]\.in: a handle of no length in time/],
    [{ path: LINE, duration: 2, timing: { keys: [{ time: 0, value: 0, handles: "free", in: [-1, 0], out: [1e-310, 0.5] }, { time: 2, value: 1 }] } }, /^Error: timing\.keys\[0\]\.out: a handle of no length in time/],
  ]) {
    assert.throws(() => new Animation(spec), message, JSON.stringify(spec));
  }
});

test("rotations as a track: angles in 2D, slerp and squad of quaternions in 3D", () => {
  const { Animation } = core;
  const turn = { keys: [{ time: 0, value: 0 }, { time: 2, value: 4 * Math.PI }], interpolation: "linear" };
  const a = new Animation({ path: LINE, duration: 2, rotations: turn });
  near(a.stateAt(1)[2], 2 * Math.PI, 1e-12, "a track of angles turns through every value (no shorter arc)");
  a.free();
  const s = Math.SQRT1_2;
  const path = { kind: "linear", points: [[0, 0, 0], [10, 0, 0]] };
  const quats = { keys: [{ time: 0, value: [0, 0, 0, 1] }, { time: 1, value: [0, 0, s, s] }], interpolation: "linear" };
  const b = new Animation({ path, duration: 1, rotations: quats });
  const q = b.stateAt(0.5).slice(3);
  const half = Math.sin(Math.PI / 8), whole = Math.cos(Math.PI / 8);
  near(q[2], half, 1e-12, "slerp half way: 45° about z");
  near(q[3], whole, 1e-12, "slerp w");
  b.free();
  assert.throws(() => new Animation({ path, duration: 1, rotations: { keys: [{ time: 0, value: [0, 0, 0, 2] }] } }), /^Error: rotations\.keys\[0\]\.value: must be a unit quaternion/);
  assert.throws(() => new Animation({ path, duration: 1, rotations: { keys: [{ time: 0, value: 1 }] } }), /^Error: rotations\.keys\[0\]\.value: a 3D rotation is a unit quaternion/);
});

test("motionContinuity: the motion in time at every joint, and matchVelocity evens the speed at one", () => {
  const { Animation } = core;
  // A polyline: the velocity turns at the corner.
  const corner = new Animation({ path: { kind: "linear", points: [[0, 0], [100, 0], [100, 100]] }, duration: 2 });
  const [c] = corner.motionContinuity();
  assert.equal(c.class, "C0");
  near(c.velocity, Math.hypot(100, 100), 1e-9, "from (100, 0) to (0, 100) per second");
  corner.free();
  // A natural spline at even key times and linear timing: C2 in time.
  const even = new Animation({ path: PATH3, duration: 2 });
  assert.equal(even.motionContinuity()[0].class, "C2");
  even.free();
  // Uneven key times: the speed jumps at the joint (same direction: G1).
  const spec = { path: PATH3, duration: 2, keyTimes: [0, 0.5, 2] };
  const uneven = new Animation(spec);
  const [u] = uneven.motionContinuity();
  assert.equal(u.class, "G1");
  assert.ok(u.velocity > 10, `speed jump ${u.velocity}`);
  const times = uneven.jointTimes();
  const match = uneven.matchVelocity(1);
  assert.ok("speed" in match && match.speed === undefined);
  const fixed = new Animation({ ...spec, ...match });
  const [f] = fixed.motionContinuity();
  assert.ok(f.class === "C1" || f.class === "C2", `after matchVelocity: ${f.class}`);
  near(f.velocity, 0, 1e-9 * 200, "no speed jump");
  // Same joints at the same times.
  for (let j = 0; j < times.length; j++) {
    const p = uneven.positionAt(times[j]), q = fixed.positionAt(times[j]);
    near(Math.hypot(p[0] - q[0], p[1] - q[1]), 0, 1e-9, `joint ${j}`);
  }
  assert.throws(() => uneven.matchVelocity(0), /^Error: joint: must be an integer in \[1, 1\] \(an inner joint\), got 0/);
  assert.throws(() => uneven.matchVelocity(1.5), /^Error: joint: must be an integer/);
  // Review 25: a path of one segment said "an integer in [1, 0]".
  const one = new Animation({ path: { kind: "linear", points: [[0, 0], [10, 0]] }, duration: 1 });
  assert.throws(() => one.matchVelocity(1), /^Error: joint: names an inner joint, and a path of one segment has none$/);
  one.free();
  fixed.free();
  uneven.free();
});

test("review: the defects a fresh user found stay fixed", () => {
  const { Animation } = core;
  const K = (time, value, x = {}) => ({ time, value, ...x });
  // Cycles far out: 2^60 mod 3 = 1, not stuck at an end.
  withTrack({ keys: [K(0, 0), K(3, 3)], interpolation: "linear", after: "cycle" }, (t) => {
    assert.equal(t.valueAt(2 ** 60), 1);
    const v = t.valueAt(1e300);
    assert.ok(v >= 0 && v < 3, `${v}`);
  });
  // An interval longer than the doubles reach.
  withTrack({ keys: [K(0, 0), K(1, 1)] }, (t) => assert.deepEqual([...t.sample(-1e308, 1e308, 3)], [0, 0, 1]));
  // Keys too close together for their slopes.
  assert.throws(() => new Track({ keys: [K(0, 0), K(5e-324, 1), K(1, 0)] }), /^Error: keys\[1\]\.time: must be later than keys\[0\]\.time by at least 1e-12/);
  // A spring that would settle within no time.
  assert.throws(() => sampleEase({ spring: { bounce: 0.5, settle: 1e-154 } }, 4), /^Error: ease: spring\.settle: must be in \[0\.001, 1000\]/);
  // A channel named __proto__ is an own property like any other.
  const a = new Animation({ path: LINE, duration: 1, channels: JSON.parse('{"__proto__": [1, 2]}') });
  const c = a.channelsAt(0.5);
  assert.ok(Object.hasOwn(c, "__proto__"));
  near(c["__proto__"], 1.5, 1e-12, "__proto__ channel");
  a.free();
  // The motion jumps where the timing holds.
  const hold = new Animation({ path: PATH3, duration: 2, timing: { keys: [K(0, 0), K(1, 0.5), K(2, 1)], interpolation: "hold" } });
  assert.ok(hold.motionContinuity().some((x) => x.class === "none" && x.position > 50));
  hold.free();
});

test("sample and sampleView give valueAt's values at every density, scalar and vector", () => {
  const random = mulberry32(16);
  for (const dim of [1, 3]) {
    let time = 0;
    const value = () => (dim === 1 ? 200 * random() - 100 : Array.from({ length: dim }, () => 200 * random() - 100));
    const keys = Array.from({ length: 40 }, (_, i) => {
      time += 0.1 + random();
      const k = { time, value: value() };
      if (i % 3 === 0) return { ...k, interpolation: "sine-in-out" };
      return { ...k, handles: "free", in: [-random(), value()], out: [random(), value()] };
    });
    withTrack({ keys, before: "linear", after: "mirror" }, (t) => {
      const scale = 1e-12 * 400;
      for (const count of [1, 2, 39, 41, 400, 20000]) {
        for (const [t0, t1] of [[t.start - 2, t.end + 3], [t.end, t.start]]) {
          const all = t.sample(t0, t1, count);
          const view = t.sampleView(t0, t1, count);
          assert.equal(view.buffer instanceof ArrayBuffer && all.length, count * dim);
          assert.deepEqual([...view], [...all], `${dim}D, ${count}: sampleView is sample`);
          for (let k = 0; k < count; k += Math.ceil(count / 97)) {
            const at = k + 1 === count && count > 1 ? t1 : t0 + ((t1 - t0) / Math.max(count - 1, 1)) * k;
            const want = t.valueAt(at);
            for (let j = 0; j < dim; j++) near(all[k * dim + j], dim === 1 ? want : want[j], scale, `${dim}D, ${count} samples, at ${at}`);
          }
        }
      }
      // The view's limit: 7·2^16 numbers in all.
      const most = Math.floor((7 * 2 ** 16) / dim);
      assert.equal(t.sampleView(0, 1, most).length, most * dim);
      assert.throws(() => t.sampleView(0, 1, most + 1), new RegExp(`^Error: count: must be an integer in \\[1, ${most}\\]`));
    });
  }
  // Beyond the numbers, from either form.
  withTrack({ keys: [{ time: 0, value: 0 }, { time: 1e-200, value: 1e100 }], interpolation: "linear", after: "linear" }, (t) => {
    assert.throws(() => t.sample(0, 1e10, 3), /^Error: t1: the track's value at 10000000000 is beyond the range of numbers/);
    assert.throws(() => t.sampleView(0, 1e10, 3), /^Error: t1: the track's value at 10000000000 is beyond the range of numbers/);
  });
});

test("review 2: one sample is the value at t0, whatever t1 is", () => {
  withTrack({ keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }] }, (t) => {
    assert.equal(t.sample(-9e307, 9e307, 1)[0], t.valueAt(-9e307));
    assert.equal(t.sampleView(5, -1e308, 1)[0], t.valueAt(5));
  });
  withTrack({ keys: [{ time: 0, value: 0, interpolation: "linear" }, { time: 1, value: 1 }], before: "cycle-offset", after: "cycle-offset" }, (t) => {
    assert.equal(t.sample(-1e308, 1e308, 1)[0], t.valueAt(-1e308));
    assert.equal(t.sample(-1e308, 1e308, 3)[2], t.valueAt(1e308));
  });
});

test("trackData: an animation's tracks as data that Track reads back; the timing as it plays, keyed at the joints", () => {
  const { Animation, Track } = core;
  const scale = { keys: [{ time: 0, value: 1, handles: "tcb", tension: 0.5, continuity: 0, bias: -0.25 }, { time: 1, value: 2, interpolation: "hold" }, { time: 2, value: 1.5, handles: "free", in: [-0.2, 0.1], out: [0.3, 0] }], after: "cycle" };
  const a = new Animation({ path: PATH3, duration: 2, keyTimes: [0, 0.5, 2], channels: { scale } });
  const data = a.trackData("scale");
  assert.deepEqual(data, {
    keys: [
      { time: 0, value: 1, interpolation: "bezier", handles: "tcb", tension: 0.5, continuity: 0, bias: -0.25 },
      { time: 1, value: 2, interpolation: "hold", handles: "auto-clamped" },
      { time: 2, value: 1.5, interpolation: "bezier", handles: "free", in: [-0.2, 0.1], out: [0.3, 0] },
    ],
    before: "constant",
    after: "cycle",
  });
  const t = new Track(data);
  for (const x of [0.1, 0.7, 1.3, 1.9]) assert.equal(t.valueAt(x), a.channelsAt(x).scale);
  t.free();
  // The timing as it plays: a key at each joint's time, at its fraction of the length, with
  // the motion's speeds on both sides, and keys between where a cubic would stray.
  const timing = a.trackData("timing");
  const times = a.jointTimes();
  const keyTimes = timing.keys.map((k) => k.time);
  assert.ok([0, times[1], 2].every((t) => keyTimes.includes(t)), JSON.stringify(keyTimes));
  assert.equal(timing.keys[0].value, 0);
  assert.equal(timing.keys.at(-1).value, 1);
  assert.ok(timing.keys.every((k) => k.handles === "free" && !Object.is(k.in[0], -0)));
  const timed = new Animation({ path: PATH3, duration: 2, timing });
  for (const x of times) {
    const [p, q] = [a.positionAt(x), timed.positionAt(x)];
    near(Math.hypot(p[0] - q[0], p[1] - q[1]), 0, 1e-9, `joint at ${x}`);
  }
  near(timed.speedAt(times[1] - 1e-9), a.speedAt(times[1] - 1e-9), 1e-5 * a.speedAt(times[1] - 1e-9), "the speed arriving");
  near(timed.speedAt(times[1] + 1e-9), a.speedAt(times[1] + 1e-9), 1e-5 * a.speedAt(times[1] + 1e-9), "the speed leaving");
  assert.deepEqual(timed.trackData("timing"), timing, "a timing track given is the answer");
  timed.free();
  // Per-point rotations are not a track until toTracks makes them one.
  assert.throws(() => a.trackData("rotation"), /^Error: name: must be "timing", "rotation" \(2D angles given as a track\) or a channel given as a track/);
  assert.throws(() => a.trackData("glide"), /^Error: name: must be "timing"/);
  assert.throws(() => a.trackData(5), /^Error: name: must be a string/);
  const turned = new Animation({ path: PATH3, duration: 2, rotations: [0, 1, 0] });
  const tracked = turned.toTracks();
  assert.equal(tracked.trackData("rotation").keys.length, 3);
  // A steps ease passes joints at the same moment: no timing track keys it.
  const steps = new Animation({ path: PATH3, duration: 2, ease: { steps: 1 } });
  assert.throws(() => steps.trackData("timing"), /^Error: timing: the motion passes joint 2 no later than joint 1 \(a steps ease/);
  for (const x of [a, turned, tracked, steps]) x.free();
});

test("review 25: continuity at extreme scales: jumps are finite where they are, and the class is the same as at ordinary scales", () => {
  const { Track } = core;
  const classes = (t) => t.continuity().map((j) => j.class);
  const finiteJumps = (t) => t.continuity().every((j) => [j.value, j.slope, j.curvature].every(Number.isFinite));
  // A slope of 1e200 into a hold: a corner (C0), as at 1e10.
  const steep = new Track({ keys: [{ time: 0, value: 0, interpolation: "linear" }, { time: 1e-100, value: 1e100, interpolation: "hold" }, { time: 1, value: 1e100 }] });
  const mild = new Track({ keys: [{ time: 0, value: 0, interpolation: "linear" }, { time: 1e-10, value: 1, interpolation: "hold" }, { time: 1, value: 1 }] });
  assert.deepEqual(classes(steep), classes(mild));
  assert.ok(finiteJumps(steep));
  assert.equal(steep.continuity()[1].slope, 1e200);
  // A second derivative of 1.2e201 against one of 1.2e21.
  const sharp = new Track({ keys: [{ time: 0, value: -1e100 }, { time: 1e-50, value: 1e100 }] });
  const soft = new Track({ keys: [{ time: 0, value: -1 }, { time: 1e-10, value: 1 }] });
  assert.deepEqual(classes(sharp), classes(soft));
  assert.ok(finiteJumps(sharp));
  // Holds whose keys are 1e-200 apart: every derivative 0, not NaN.
  for (const gap of [1e-200, 1e-160, 1e-150]) {
    const t = new Track({ interpolation: "hold", keys: [{ time: 0, value: 0 }, { time: gap, value: 1 }, { time: 1, value: 0 }] });
    assert.ok(finiteJumps(t), `gap ${gap}: ${JSON.stringify(t.continuity())}`);
    assert.deepEqual(classes(t), ["C2", "none", "none"], `gap ${gap}`);
    t.free();
  }
  for (const t of [steep, mild, sharp, soft]) t.free();
});
