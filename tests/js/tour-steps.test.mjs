// The tour's steps on the bad things and on timing by hand: each opens from its link, and
// what its text claims is what the core measures on the scene it shows.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, freshPage, scene, screen, waitFrames, shot } from "./browser.mjs";
import { STEPS } from "../../www/js/tour.js";

let env;
before(async () => (env = await open()));
after(() => env?.close());

/** A fresh page at the tour step titled `title`, opened by its link, paused. */
async function step(title) {
  const i = STEPS.findIndex((s) => s.title === title);
  assert.ok(i >= 0, title);
  const p = await freshPage(env);
  await p.evaluate((i) => (location.hash = `#tour=${i + 1}`), i);
  await p.waitForFunction((i) => window.inbetween.tour.index === i, i);
  await p.evaluate(() => (window.inbetween.store.playing = false));
  await waitFrames(p, 2);
  assert.equal(await p.textContent("#tour-title"), title);
  return p;
}

/** Whether two of the polyline's non-adjacent pieces cross. */
function crosses(pts) {
  const side = (a, b, c) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  for (let i = 0; i + 1 < pts.length; i++) {
    for (let j = i + 2; j + 1 < pts.length; j++) {
      const [a, b, c, d] = [pts[i], pts[i + 1], pts[j], pts[j + 1]];
      if (side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0) return true;
    }
  }
  return false;
}

test("overshoot: Catmull-Rom at tension −1 bulges past its keys, the natural ghost rings", async () => {
  const p = await step("Bad things: overshoot");
  const r = await p.evaluate(() => {
    const { store, overlays } = window.inbetween;
    const ys = store.curve.sample(400).filter((_, i) => i % 2 === 1);
    const keys = store.scene.keys.map((k) => k.y);
    return { lo: Math.min(...ys), hi: Math.max(...ys), klo: Math.min(...keys), khi: Math.max(...keys), ghost: overlays.show.ghost, on: overlays.show.on.ghost };
  });
  assert.ok(r.lo < r.klo - 10 && r.hi > r.khi + 10, JSON.stringify(r));
  assert.deepEqual([r.ghost, r.on], ["natural", true]);
  await shot(p, "tour-overshoot");
  assert.deepEqual(p.errors, []);
});

test("a cusp and a loop: the velocity vanishes half-way along the first segment, the second crosses itself", async () => {
  const p = await step("Bad things: a cusp and a loop");
  const r = await p.evaluate(() => {
    const c = window.inbetween.store.curve;
    const d = c.derivativeAt(0.25, 1);
    const far = c.derivativeAt(0.1, 1);
    const pts = [];
    for (let i = 0; i <= 200; i++) pts.push([...c.pointAt(0.5 + (0.5 * i) / 200)]);
    return { cusp: Math.hypot(...d), far: Math.hypot(...far), pts };
  });
  assert.ok(r.cusp < 1e-9 * r.far, JSON.stringify(r.cusp));
  assert.ok(crosses(r.pts), "the second segment crosses itself");
  assert.deepEqual(p.errors, []);
});

test("G1 against C1: the aligned key is G1 and the motion's speed jumps there; mirrored makes it C1", async () => {
  const p = await step("G1 against C1");
  const at = () => p.evaluate(() => {
    const { store } = window.inbetween;
    const joint = store.curve.continuity().find((j) => j.joint === 1);
    const motion = store.animation.motionContinuity().find((j) => j.joint === 1);
    return { curve: joint.class, motion: motion?.class, jump: motion?.velocity };
  });
  const g1 = await at();
  assert.equal(g1.curve, "G1");
  assert.ok(g1.jump > 1, JSON.stringify(g1));
  const k = (await scene(p)).keys[1];
  await p.mouse.click(...(await screen(p, k.x, k.y)));
  assert.equal(await p.inputValue("#key-joint"), "aligned");
  await p.selectOption("#key-joint", "mirrored");
  assert.equal((await at()).curve, "C1");
  assert.deepEqual(p.errors, []);
});

test("per-key eases and holds: the timing track's keys say how to reach the next; a hold waits, then jumps", async () => {
  const p = await step("Timing by hand: per-key eases and holds");
  const r = await p.evaluate(() => {
    const { store, graph } = window.inbetween;
    const a = store.animation;
    const [x0, y0] = a.positionAt(1.6);
    const [x1, y1] = a.positionAt(2.9);
    const jump = a.motionContinuity().find((j) => Math.abs(j.time - 3) < 1e-9);
    return { still: Math.hypot(x1 - x0, y1 - y0), jump: jump?.class, active: graph.active, kinds: store.scene.tracks.timing.keys.map((k) => k.interpolation) };
  });
  assert.equal(r.still, 0);
  assert.equal(r.jump, "none");
  assert.equal(r.active, "timing");
  assert.deepEqual(r.kinds, ["cubic-in-out", "hold", "bounce-out", "linear", undefined]);
  assert.equal(await p.isDisabled("#ease"), true, "the scene's ease is not in force");
  await p.locator("#graph").scrollIntoViewIfNeeded();
  await shot(p, "tour-per-key-eases");
  assert.deepEqual(p.errors, []);
});

test("the speed graph step shows the speed graph of its timing track", async () => {
  const p = await step("The speed graph");
  assert.equal(await p.isChecked("#graph-speed"), true);
  assert.equal(await p.evaluate(() => window.inbetween.graph.speed), true);
  // Leaving the tour brings back the value graph and the scene from before.
  await p.click("#tour-leave");
  assert.equal(await p.isChecked("#graph-speed"), false);
  assert.equal((await scene(p)).tracks, null);
  assert.deepEqual(p.errors, []);
});

test("auto against auto-clamped: auto overshoots its keys, auto-clamped on every key does not", async () => {
  const p = await step("Auto-clamped against auto");
  const over = () => p.evaluate(() => {
    const t = new window.inbetween.store.core.Track(window.inbetween.store.scene.tracks.scale);
    const o = t.overshoot().reduce((m, s) => Math.max(m, s.above, s.below), 0);
    t.free();
    return o;
  });
  assert.ok((await over()) > 0.01);
  assert.equal(await p.evaluate(() => window.inbetween.graph.active), "scale");
  // Compare handles: the same keys in each mode, with the overshoot the core measures.
  await p.check("#graph-compare");
  const expected = await p.evaluate(() => ["auto-clamped", "monotone", "tcb"].map((handles) => {
    const keys = window.inbetween.store.scene.tracks.scale.keys.map(({ time, value }) => ({ time, value, handles }));
    const t = new window.inbetween.store.core.Track({ keys });
    const o = t.overshoot().reduce((m, s) => Math.max(m, s.above, s.below), 0);
    t.free();
    return o;
  }));
  assert.deepEqual(expected.slice(0, 2), [0, 0], "auto-clamped and monotone never overshoot");
  assert.ok(expected[2] > 0.01, "TCB at 0, 0, 0 (Catmull-Rom's slopes) does");
  const legend = await p.textContent("#graph-legend");
  assert.match(legend, /auto-clamped \(long dashes\): overshoot none, C1 at its weakest key/);
  assert.match(legend, /monotone \(dots\): overshoot none/);
  assert.ok(legend.includes(`tcb (dash-dot): overshoot ${expected[2].toPrecision(2)}×`), legend);
  await p.focus("#graph");
  await p.keyboard.press("a");
  await p.selectOption("#graph-handles", "auto-clamped");
  assert.equal(await over(), 0);
  assert.deepEqual(p.errors, []);
});

test("the twist: the rotation track turns the long way round; the keys' own angles take the shorter arc", async () => {
  const p = await step("Bad things: the twist");
  const turn = () => p.evaluate(() => {
    const a = window.inbetween.store.animation;
    // The angle turned over the first stretch, sampled finely (the object's own angle).
    let total = 0;
    let prev = a.stateAt(0)[2];
    for (let i = 1; i <= 200; i++) {
      const now = a.stateAt((2 * i) / 200)[2];
      total += now - prev;
      prev = now;
    }
    return (total * 180) / Math.PI;
  });
  const long = await turn();
  assert.ok(Math.abs(long - 340) < 1e-6, `the track turns ${long}°`);
  assert.equal(await p.evaluate(() => window.inbetween.graph.active), "rotation");
  await p.click("#graph-remove"); // Use the keys' values
  const short = await turn();
  assert.ok(Math.abs(short + 20) < 1, `per key: ${short}°`);
  assert.deepEqual(p.errors, []);
});
