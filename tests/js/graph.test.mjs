// End-to-end tests of the graph editor: every gesture through the mouse and the keyboard,
// its effect on the scene's tracks and on the stage (the core's Animation of the scene), and
// its undo.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, shot, scene, freshPage, screen, waitFrames } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

/** A fresh, paused page with the graph in view. */
async function fresh(opts) {
  const p = await freshPage(env, opts);
  await p.evaluate(() => {
    window.inbetween.store.playing = false;
    window.inbetween.store.time = 0;
  });
  await p.locator("#graph").scrollIntoViewIfNeeded();
  await waitFrames(p, 2);
  return p;
}

/** Page coordinates of the graph's points: `which` "keys" or "handles", the first that
 *  `pred` takes. */
async function point(p, which, pred) {
  await p.locator("#graph").scrollIntoViewIfNeeded();
  await waitFrames(p, 1);
  const all = await p.evaluate((which) => window.inbetween.graph.points()[which], which);
  const r = await p.locator("#graph").boundingBox();
  const q = all.find(pred);
  assert.ok(q, `no ${which} point like that in ${JSON.stringify(all)}`);
  return [r.x + q.x, r.y + q.y];
}

/** The graph's mapping of the active track at this moment: [time, value] at page (x, y). */
const valueAt = (p, x, y) => p.evaluate(([x, y]) => {
  const g = window.inbetween.graph;
  const r = g.els.canvas.getBoundingClientRect();
  const a = g.axes(g.active);
  return [a.t(x - r.left), a.v(y - r.top)];
}, [x, y]);

async function drag(p, [x, y], [dx, dy], { alt = false } = {}) {
  await p.mouse.move(x, y);
  if (alt) await p.keyboard.down("Alt");
  await p.mouse.down();
  await p.mouse.move(x + dx / 2, y + dy / 2);
  await p.mouse.move(x + dx, y + dy);
  await p.mouse.up();
  if (alt) await p.keyboard.up("Alt");
  await waitFrames(p, 1);
}

/** The stage's state equals a fresh core Animation of the scene's spec at `times`. */
async function stagePlaysTheScene(p, times) {
  const diffs = await p.evaluate(async (times) => {
    const { store } = window.inbetween;
    const { animationSpec } = await import("./js/scene.js");
    const a = new store.core.Animation(animationSpec(store.scene));
    const out = times.map((t) => {
      const [x, y] = a.positionAt(t);
      const [u, v] = store.animation.positionAt(t);
      return Math.hypot(x - u, y - v);
    });
    a.free();
    return out;
  }, times);
  // toTracks keeps the motion to 1e-6 of the values (README): far below a pixel.
  for (const d of diffs) assert.ok(d < 1e-3, `the stage is ${d} px from the scene's motion`);
}

test("dragging a timing key makes the timing a track, moves the stage's motion, and undoes", async () => {
  const p = await fresh();
  assert.equal((await scene(p)).tracks, null);
  const [x, y] = await point(p, "keys", (k) => k.i === 3);
  const [t0, v0] = await valueAt(p, x, y);
  await drag(p, [x, y], [30, -25]);
  const [t1, v1] = await valueAt(p, x + 30, y - 25);
  const s = await scene(p);
  const k = s.tracks.timing.keys[3];
  const before = JSON.parse(await p.evaluate(() => window.inbetween.store.history.past.at(-1)));
  assert.equal(before.tracks, null);
  // The key moved by what the pointer moved, in the graph's units (from where it was: the
  // pointer grabbed it within a pixel of its centre).
  const was = await p.evaluate(async () => {
    const { store } = window.inbetween;
    const { animationSpec } = await import("./js/scene.js");
    const a = new store.core.Animation(animationSpec(JSON.parse(store.history.past.at(-1))));
    const k = a.toTracks().trackData("timing").keys[3];
    a.free();
    return k;
  });
  assert.ok(Math.abs(k.value - (was.value + (v1 - v0))) < 1e-9 && Math.abs(k.time - (was.time + (t1 - t0))) < 1e-9, JSON.stringify({ k, was, t1, v1 }));
  // The object is where the timing track says: the fraction of the path's length.
  const [d, len] = await p.evaluate((t) => [window.inbetween.store.animation.distanceAt(t), window.inbetween.store.animation.pathLength], k.time);
  assert.ok(Math.abs(d / len - k.value) < 1e-9, `${d / len} vs ${k.value}`);
  await stagePlaysTheScene(p, [0.5, k.time, 4]);
  // Speed and ease are not in force: their fields say so.
  assert.equal(await p.isDisabled("#speed"), true);
  await p.click("#undo");
  assert.equal((await scene(p)).tracks, null);
  assert.equal(await p.isDisabled("#speed"), false);
  await p.click("#redo");
  assert.deepEqual((await scene(p)).tracks.timing.keys[3], k);
  // Use speed and ease: back to the speed and ease, one undoable edit.
  await p.click("#graph-remove");
  assert.equal((await scene(p)).tracks, null);
  assert.deepEqual(p.errors, []);
});

test("a track's handles: dragging one aligns the pair, Alt breaks it, and the modes apply to the selection", async () => {
  const p = await fresh();
  await p.fill("#graph-add-name", "opacity");
  await p.click("#graph-add button");
  let s = await scene(p);
  assert.deepEqual(s.tracks.opacity.keys.map((k) => [k.time, k.value]), [[0, 1], [6, 1]]);
  // Double-click in the middle adds a key on the curve, then drag it down to 0.2.
  const [x0, y0] = await point(p, "keys", (k) => k.i === 0);
  const [x1] = await point(p, "keys", (k) => k.i === 1);
  await p.mouse.dblclick((x0 + x1) / 2, y0);
  s = await scene(p);
  assert.equal(s.tracks.opacity.keys.length, 3);
  const mid = s.tracks.opacity.keys[1];
  assert.ok(Math.abs(mid.time - 3) < 0.05 && Math.abs(mid.value - 1) < 1e-9, JSON.stringify(mid));
  const [mx, my] = await point(p, "keys", (k) => k.i === 1);
  await drag(p, [mx, my], [0, 60]);
  s = await scene(p);
  const low = s.tracks.opacity.keys[1].value;
  assert.ok(low < 0.9, `dragged down to ${low}`);
  // The stage draws the object with that opacity at the key's time.
  const at = s.tracks.opacity.keys[1].time;
  const o = await p.evaluate((t) => window.inbetween.store.animation.channelsAt(t).opacity, at);
  assert.ok(Math.abs(o - low) < 1e-9);
  await p.evaluate((t) => (window.inbetween.store.time = t), at);
  await waitFrames(p, 2);
  assert.ok(Math.abs((await p.evaluate(() => window.inbetween.object.opacity)) - low) < 1e-9);

  // An auto-clamped key's out handle dragged: the key becomes aligned, its in handle opposite.
  const [hx, hy] = await point(p, "handles", (h) => h.i === 1 && h.side === "out");
  await drag(p, [hx, hy], [0, -30]);
  s = await scene(p);
  let k = s.tracks.opacity.keys[1];
  assert.equal(k.handles, "aligned");
  const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
  const resolved = await p.evaluate(() => window.inbetween.graph.entry("opacity").resolved[1]);
  assert.ok(Math.abs(cross(resolved.in, resolved.out)) < 1e-9 && resolved.in[0] < 0 && resolved.out[0] > 0, JSON.stringify(resolved));
  assert.ok(resolved.out[1] > 0);
  // Alt-drag breaks the pair: the in handle stays where it was.
  const kept = resolved.in;
  const [ix, iy] = await point(p, "handles", (h) => h.i === 1 && h.side === "in");
  await drag(p, [ix, iy], [0, 40], { alt: true });
  k = (await scene(p)).tracks.opacity.keys[1];
  assert.equal(k.handles, "free");
  assert.deepEqual(k.out, (await p.evaluate(() => window.inbetween.graph.entry("opacity").resolved[1])).out);
  assert.notDeepEqual(k.in, kept);

  // Interpolation: hold after the selected key: the value holds until the next key.
  await p.selectOption("#graph-interpolation", JSON.stringify("hold"));
  k = (await scene(p)).tracks.opacity.keys[1];
  assert.equal(k.interpolation, "hold");
  const held = await p.evaluate((t) => window.inbetween.store.animation.channelsAt(t).opacity, at + 1);
  assert.ok(Math.abs(held - k.value) < 1e-12);
  // TCB with its sliders.
  await p.selectOption("#graph-handles", "tcb");
  assert.equal(await p.isVisible("#graph-tension"), true);
  await p.locator("#graph-tension").fill("0.5");
  k = (await scene(p)).tracks.opacity.keys[1];
  assert.deepEqual([k.handles, k.tension, k.continuity, k.bias], ["tcb", 0.5, 0, 0]);
  // Each was one undoable edit.
  for (const want of ["tcb", "free", "free", "aligned"]) {
    await p.click("#undo");
    assert.equal((await scene(p)).tracks.opacity.keys[1].handles, want);
  }
  await shot(p, "graph-handles");
  assert.deepEqual(p.errors, []);
});

test("box selection picks keys, Delete removes them, and a track keeps its least keys", async () => {
  const p = await fresh();
  const r = await p.locator("#graph").boundingBox();
  // Drag a box over the whole graph: every timing key.
  await drag(p, [r.x + r.width - 4, r.y + 4], [-(r.width - 8), r.height - 8]);
  const n = (await p.evaluate(() => window.inbetween.graph.entry("timing").data.keys.length));
  assert.equal(await p.evaluate(() => window.inbetween.graph.selection.size), n);
  // Deleting every key would leave no timing: refused, said, nothing changed.
  await p.focus("#graph");
  await p.keyboard.press("Delete");
  assert.match(await p.textContent("#status"), /timing track keeps at least 2 keys/);
  assert.equal((await scene(p)).tracks, null);
  // A box over the middle keys (Shift adds to an empty selection).
  await p.keyboard.press("Escape");
  const [ax, ay] = await point(p, "keys", (k) => k.i === 2);
  const [bx, by] = await point(p, "keys", (k) => k.i === 3);
  await p.keyboard.down("Shift");
  await drag(p, [ax - 6, Math.min(ay, by) - 6], [bx - ax + 12, Math.abs(by - ay) + 12]);
  await p.keyboard.up("Shift");
  assert.deepEqual(await p.evaluate(() => [...window.inbetween.graph.selection].sort()), [2, 3]);
  await p.keyboard.press("Delete");
  assert.equal((await scene(p)).tracks.timing.keys.length, n - 2);
  await p.keyboard.press("Control+z");
  assert.equal((await scene(p)).tracks, null);
  assert.deepEqual(p.errors, []);
});

test("the speed graph: dragging a key's speed sets the timing's slope there, live on the stage", async () => {
  const p = await fresh();
  await p.check("#graph-speed");
  const [x, y] = await point(p, "keys", (k) => k.i === 2 && k.side === "out");
  await drag(p, [x, y], [0, -40]);
  const s = await scene(p);
  const key = s.tracks.timing.keys[2];
  const [, speed] = await valueAt(p, x, y - 40);
  const got = await p.evaluate((t) => window.inbetween.store.animation.speedAt(t + 1e-6), key.time);
  // The speed axis was refitted at the drag's end: compare with the value dragged to, as
  // the core's speed just after the key.
  const len = await p.evaluate(() => window.inbetween.store.animation.pathLength);
  assert.ok(Math.abs(key.out[1] / key.out[0] * len - got) < 1e-3 * got, `${key.out[1] / key.out[0] * len} vs ${got}`);
  assert.ok(got > 0 && Number.isFinite(speed));
  // Its in side kept its own speed: the key was free (keyed speed jumps at joints).
  await p.click("#undo");
  assert.equal((await scene(p)).tracks, null);
  assert.deepEqual(p.errors, []);
});

test("dragging an in-between of the onion skin along the path retimes the motion through it", async () => {
  const p = await fresh();
  await p.check('[data-overlay="onion"]');
  await p.evaluate(() => window.scrollTo(0, 0));
  await waitFrames(p, 2);
  // The in-between at frame 5 (12 fps; mid-segment, away from the keys): drag it a little
  // further along the curve.
  const { from, to, time } = await p.evaluate(() => {
    const { store } = window.inbetween;
    const s = store.animation.inbetweens(12);
    const k = 5;
    const u = store.animation.uAt(k / 12) + 0.03;
    const [x, y] = store.curve.pointAt(u);
    return { from: [s[3 * k], s[3 * k + 1]], to: [x, y], time: k / 12 };
  });
  const [fx, fy] = await screen(p, ...from);
  const [tx, ty] = await screen(p, ...to);
  await p.mouse.move(fx, fy);
  await p.mouse.down();
  await p.mouse.move((fx + tx) / 2, (fy + ty) / 2);
  await p.mouse.move(tx, ty);
  await p.mouse.up();
  const s = await scene(p);
  assert.equal(s.keys.length, 7, "no key was added to the path");
  const k = s.tracks.timing.keys.find((k) => Math.abs(k.time - time) < 1e-9);
  assert.ok(k, JSON.stringify(s.tracks.timing.keys.map((k) => k.time)));
  assert.equal(k.handles, "monotone");
  // At that moment the object is where the in-between was dropped (to the pointer's pixel).
  const [x, y] = await p.evaluate((t) => window.inbetween.store.animation.positionAt(t), time);
  assert.ok(Math.hypot(x - to[0], y - to[1]) < 2, `${x}, ${y} vs ${to}`);
  await stagePlaysTheScene(p, [time, 2, 5]);
  await shot(p, "graph-inbetween");
  await p.keyboard.press("Control+z");
  assert.equal((await scene(p)).tracks, null);
  assert.deepEqual(p.errors, []);
});

test("match velocity and the ease gallery act on the selected timing keys", async () => {
  const p = await fresh();
  // Make the timing a track (a drag of nothing: a click on key 3 selects it, converts nothing).
  const [x, y] = await point(p, "keys", (k) => k.i === 3);
  await drag(p, [x, y], [0, 0]);
  assert.equal((await scene(p)).tracks, null, "a click is not an edit");
  await p.click("#graph-match");
  const k = (await scene(p)).tracks.timing.keys[3];
  assert.ok(Math.abs(k.in[1] / k.in[0] - k.out[1] / k.out[0]) < 1e-12, JSON.stringify(k));
  // The motion's continuity at that joint is now at least G1-in-time: one speed both sides.
  const c = await p.evaluate((t) => window.inbetween.store.animation.motionContinuity().find((j) => Math.abs(j.time - t) < 1e-9), k.time);
  assert.ok(!c || c.velocity < 1e-6 * 400, JSON.stringify(c));
  // The ease gallery with a timing key selected: the ease goes to the stretch after it.
  await p.click(".gallery summary");
  await p.click('[aria-label="ease bounce-out"]');
  const s = await scene(p);
  assert.equal(s.tracks.timing.keys[3].interpolation, "bounce-out");
  assert.equal(s.ease, "linear", "the scene's ease is not the target");
  await p.click("#undo");
  assert.equal((await scene(p)).tracks.timing.keys[3].interpolation, "bezier");
  assert.deepEqual(p.errors, []);
});

test("tracks survive a reload and a share link, and a new duration scales them", async () => {
  const p = await fresh();
  const [x, y] = await point(p, "keys", (k) => k.i === 4);
  await drag(p, [x, y], [20, 0]);
  const tracks = (await scene(p)).tracks;
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.deepEqual((await scene(p)).tracks, tracks);
  await p.fill("#duration", "12");
  await p.press("#duration", "Enter");
  const s = await scene(p);
  assert.deepEqual(s.tracks.timing.keys.map((k) => k.time), tracks.timing.keys.map((k) => 2 * k.time));
  assert.deepEqual(s.tracks.timing.keys.map((k) => k.value), tracks.timing.keys.map((k) => k.value));
  await p.click("#share");
  const url = await p.inputValue("#share-url");
  const q = await fresh();
  await q.goto(url);
  await q.waitForFunction(() => window.inbetween?.frames > 2);
  assert.deepEqual((await scene(q)).tracks, s.tracks);
  assert.deepEqual(p.errors, []);
  assert.deepEqual(q.errors, []);
});

test("the graph editor at a desktop and a phone size", async () => {
  for (const [w, h] of [[1280, 800], [390, 844]]) {
    const p = await fresh({ width: w, height: h });
    const [x, y] = await point(p, "keys", (k) => k.i === 3);
    await drag(p, [x, y], [10, -20]);
    await p.locator(".graph").screenshot({ path: new URL(`../../test-results/screenshots/graph-${w}.png`, import.meta.url).pathname });
    // Nothing of the panel is wider than the screen.
    const over = await p.evaluate(() => [...document.querySelectorAll(".graph *")].filter((e) => e.getBoundingClientRect().right > innerWidth + 1).map((e) => e.id || e.className));
    assert.deepEqual(over, []);
    assert.deepEqual(p.errors, []);
  }
});
