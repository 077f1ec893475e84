// End-to-end: the mathematics overlays and the plots.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, page, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

const OVERLAYS = ["polygon", "decasteljau", "subdivision", "continuity", "frenet", "ghost", "onion"];

/** A fingerprint of the stage's pixels, after two frames at a fixed time. */
async function pixels(p) {
  await p.evaluate(() => new Promise((done) => {
    const f0 = window.inbetween.frames;
    const tick = () => (window.inbetween.frames >= f0 + 2 ? done() : requestAnimationFrame(tick));
    tick();
  }));
  return p.evaluate(() => {
    const { view } = window.inbetween;
    const d = view.ctx.getImageData(0, 0, view.canvas.width, view.canvas.height).data;
    let inked = 0, sum = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i]) { inked++; sum = (sum + d[i - 3] * 3 + d[i - 2] * 5 + d[i - 1] * 7 + i) % 1e9; }
    return { inked, sum };
  });
}

async function paused(p) {
  await p.evaluate(() => localStorage.clear());
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  await p.evaluate(() => {
    const { store } = window.inbetween;
    store.playing = false;
    store.time = 1.3;
  });
}

test("each overlay toggles and draws", async () => {
  const p = await page(env, "");
  await paused(p);
  const base = await pixels(p);
  for (const o of OVERLAYS) {
    await p.check(`[data-overlay=${o}]`);
    const on = await pixels(p);
    assert.notDeepEqual(on, base, `${o} changes the stage`);
    await shot(p, `overlay-${o}`);
    await p.uncheck(`[data-overlay=${o}]`);
    assert.deepEqual(await pixels(p), base, `${o} off restores the stage`);
  }
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("overlays stay in step while a key is dragged", async () => {
  const p = await page(env, "");
  await paused(p);
  await p.check("[data-overlay=decasteljau]");
  await p.check("[data-overlay=subdivision]");
  const check = () => p.evaluate(() => {
    const { overlays, store } = window.inbetween;
    const q = store.curve.pointAt(overlays.show.u);
    const [x, y] = overlays.decasteljauPoint;
    const shown = Number(document.getElementById("flatten-count").textContent);
    const flat = store.curve.flatten(overlays.show.epsilon).length / 2 - 1;
    const tol = Number(document.getElementById("tolerance-count").textContent);
    const tolFlat = store.curve.flattenTolerance(overlays.show.tolerance).length / 2 - 1;
    return { off: Math.hypot(x - q[0], y - q[1]), shown, flat, tol, tolFlat };
  });
  const k = await p.evaluate(() => window.inbetween.store.scene.keys[2]);
  const at = await p.evaluate(([x, y]) => {
    const { view } = window.inbetween;
    const r = view.canvas.getBoundingClientRect();
    const [sx, sy] = view.toScreen(x, y);
    return [r.left + sx, r.top + sy];
  }, [k.x, k.y]);
  await p.mouse.move(at[0], at[1]);
  await p.mouse.down();
  for (let i = 1; i <= 8; i++) {
    await p.mouse.move(at[0] + 12 * i, at[1] + 9 * i);
    await p.evaluate(() => new Promise((d) => requestAnimationFrame(() => requestAnimationFrame(d))));
    const c = await check();
    assert.ok(c.off < 1e-9, "the de Casteljau point lies on the curve");
    assert.equal(c.shown, c.flat, "the count shown is flatten(ε)'s");
    assert.equal(c.tol, c.tolFlat, "the tolerance count is flattenTolerance's");
  }
  await p.mouse.up();
  // Moving the ε slider changes the count.
  const before = (await check()).shown;
  await p.fill("#eps", "-4");
  await p.dispatchEvent("#eps", "input");
  await p.evaluate(() => new Promise((d) => requestAnimationFrame(() => requestAnimationFrame(d))));
  assert.ok((await check()).shown > before, "a smaller ε gives more pieces");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("joint badges explain the jumps on hover, and the plots draw with cursors", async () => {
  const p = await page(env, "");
  await paused(p);
  await p.check("[data-overlay=continuity]");
  await pixels(p);
  const badge = await p.evaluate(() => {
    const { overlays, view } = window.inbetween;
    const b = overlays.badges[1];
    const r = view.canvas.getBoundingClientRect();
    const [sx, sy] = view.toScreen(b.x, b.y);
    return { x: r.left + sx, y: r.top + sy, cls: b.class };
  });
  await p.mouse.move(badge.x, badge.y);
  const tip = await p.textContent("#tip");
  assert.match(tip, new RegExp(`joint 1: ${badge.cls}`));
  assert.match(tip, /in dQ\/dt/);
  await shot(p, "continuity-tip");
  for (const id of ["plot-blend", "plot-motion", "plot-ease"]) {
    const inked = await p.evaluate((id) => {
      const c = document.getElementById(id);
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) n += d[i] > 0;
      return n;
    }, id);
    assert.ok(inked > 200, `${id} draws (${inked} pixels)`);
  }
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("every step of the guided tour loads its scene and overlays", async () => {
  const p = await page(env, "");
  await p.evaluate(() => localStorage.clear());
  await p.click("#tour-start");
  const steps = await p.evaluate(() => import("./js/tour.js").then((m) => m.STEPS.map((s) => ({ kind: s.scene.kind, overlays: s.overlays, title: s.title }))));
  for (let i = 0; i < steps.length; i++) {
    const got = await p.evaluate(() => ({
      kind: window.inbetween.store.scene.kind,
      on: Object.entries(window.inbetween.overlays.show.on).filter(([, v]) => v).map(([k]) => k),
      title: document.getElementById("tour-title").textContent,
    }));
    assert.equal(got.kind, steps[i].kind, `step ${i + 1}`);
    assert.deepEqual(got.on.sort(), [...steps[i].overlays].sort(), `step ${i + 1} overlays`);
    assert.equal(got.title, steps[i].title);
    await p.evaluate(() => new Promise((d) => requestAnimationFrame(() => requestAnimationFrame(d))));
    await shot(p, `tour-${String(i + 1).padStart(2, "0")}`);
    if (i + 1 < steps.length) await p.click("#tour-next");
  }
  // The person's own scene is one undo away from the tour's first step... and all the way back.
  assert.equal(await p.isDisabled("#tour-next"), true);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the 3D view orbits, and the naive interpolation twists where slerp and squad do not", async () => {
  const p = await page(env, "");
  const box = await p.locator("#view3d").boundingBox();
  await p.locator("#view3d").scrollIntoViewIfNeeded();
  const box2 = await p.locator("#view3d").boundingBox();
  const yaw0 = await p.evaluate(() => window.inbetween.view3d.yaw);
  await p.mouse.move(box2.x + box2.width / 2, box2.y + box2.height / 2);
  await p.mouse.down();
  await p.mouse.move(box2.x + box2.width / 2 + 80, box2.y + box2.height / 2 + 20, { steps: 4 });
  await p.mouse.up();
  assert.ok(Math.abs((await p.evaluate(() => window.inbetween.view3d.yaw)) - yaw0) > 0.5, "dragging orbits");
  void box;
  const steps = await p.evaluate(() => {
    const { core, view3d } = window.inbetween;
    const { keys, closed } = view3d.built;
    const worst = {};
    for (const mode of ["slerp", "squad", "naive"]) {
      let prev = null, max = 0, norm = 0;
      for (let k = 0; k <= 2000; k++) {
        const q = core.interpolateQuaternions(keys, closed, mode, k / 2000);
        norm = Math.max(norm, Math.abs(Math.hypot(...q) - 1));
        if (prev) {
          const dot = Math.abs(q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3]);
          max = Math.max(max, 2 * Math.acos(Math.min(1, dot)));
        }
        prev = q;
      }
      worst[mode] = { max, norm };
    }
    return worst;
  });
  console.log(`largest rotation per 1/2000 of the path: slerp ${steps.slerp.max.toFixed(4)}, squad ${steps.squad.max.toFixed(4)}, naive ${steps.naive.max.toFixed(4)} rad`);
  assert.ok(steps.slerp.max < 0.05 && steps.squad.max < 0.05, "slerp and squad turn smoothly");
  assert.ok(steps.naive.max > 5 * steps.slerp.max, "the naive interpolation jumps");
  for (const m of Object.values(steps)) assert.ok(m.norm < 1e-12);
  await shot(p, "view3d");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("T·M·G in numbers: the segment's own M and G, T at its t, Q(t) where the object is, live while a key is dragged", async () => {
  const p = await page(env);
  await paused(p);
  const table = (id) => p.$$eval(`#tmg-${id} tr`, (rows) => rows.map((r) => [...r.children].map((c) => c.textContent)));
  const caption = () => p.textContent("#tmg-caption");
  const frames = (n = 2) => p.evaluate((n) => new Promise((done) => {
    const f0 = window.inbetween.frames;
    const tick = () => (window.inbetween.frames >= f0 + n ? done() : requestAnimationFrame(tick));
    tick();
  }), n);
  // A two-segment Bézier: segment 1's G is its key, two handles and the next key.
  await p.evaluate(() => {
    const { store } = window.inbetween;
    store.commit({ ...store.scene, kind: "bezier", closed: false, keyTimes: null,
      keys: [{ x: 100, y: 400, angle: 0, scale: 1 }, { x: 400, y: 200, angle: 0, scale: 1 }, { x: 800, y: 420, angle: 0, scale: 1 }],
      handles: [[[150, 200], [300, 150]], [[500, 250], [700, 500]]] });
    store.time = 4.5; // three quarters of the way: segment 2 of 2 at t = 0.5
  });
  await frames();
  assert.match(await caption(), /^Segment 2 of 2 at t = 0\.5 \(the object's\); M is Bézier's/);
  const M = await p.evaluate(() => window.inbetween.core.basisMatrix("bezier"));
  assert.deepEqual(await table("M"), M.map((row) => row.map(String)));
  assert.deepEqual(await table("G"), [["V₀", "400", "200"], ["V₁", "500", "250"], ["V₂", "700", "500"], ["V₃", "800", "420"]]);
  assert.deepEqual(await table("T"), [["0.125", "0.25", "0.5", "1"]]);
  const object = await p.evaluate(() => window.inbetween.object);
  assert.deepEqual(await table("Q"), [[String(Number(object.x.toFixed(1))), String(Number(object.y.toFixed(1)))]]);
  // Centripetal Catmull-Rom: the segment's own basis is Hermite's, its tangents in G.
  await p.evaluate(() => {
    const { store } = window.inbetween;
    store.commit({ ...store.scene, kind: "catmull-rom", alpha: 0.5, handles: null });
  });
  await frames();
  assert.match(await caption(), /M is Hermite's, with the tangents this segment's knots give/);
  assert.deepEqual((await table("G")).map((r) => r[0]), ["P₁", "P₄", "R₁", "R₄"]);
  assert.deepEqual(await table("M"), [["2", "-2", "1", "1"], ["-3", "3", "-2", "-1"], ["0", "0", "1", "0"], ["1", "0", "0", "0"]]);
  // The pointer on the curve near the first key: segment 1 is in focus, and while that key
  // is dragged G follows it.
  const { screen } = await import("./browser.mjs");
  const on = await p.evaluate(() => [...window.inbetween.store.curve.pointAt(0.3)]);
  const [hx, hy] = await screen(p, on[0], on[1]);
  await p.mouse.move(hx, hy);
  await frames();
  assert.match(await caption(), /^Segment 1 of 2 at t = 0\.[56]\d* \(under the pointer\)/);
  const [kx, ky] = await screen(p, 100, 400);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.mouse.move(kx + 40, ky - 30, { steps: 4 });
  await frames();
  const g = await table("G");
  const key = await p.evaluate(() => window.inbetween.store.scene.keys[0]);
  assert.deepEqual(g[0], ["P₁", String(Number(key.x.toFixed(1))), String(Number(key.y.toFixed(1)))], "G follows the dragged key");
  await p.mouse.up();
  await shot(p, "tmg-table");
  // Linear: T = [t 1], M 2×2, G two rows; a B-spline's M in its sixths.
  await p.mouse.move(5, 5);
  await p.evaluate(() => { const { store } = window.inbetween; store.commit({ ...store.scene, kind: "linear" }); });
  await frames();
  assert.equal((await table("T"))[0].length, 2);
  assert.deepEqual(await table("M"), [["-1", "1"], ["1", "0"]]);
  assert.deepEqual((await table("G")).map((r) => r[0]), ["P₀", "P₁"]);
  await p.evaluate(() => { const { store } = window.inbetween; store.commit({ ...store.scene, kind: "bspline", clamped: true }); });
  await frames();
  assert.deepEqual(await table("M"), [["-1/6", "1/2", "-1/2", "1/6"], ["1/2", "-1", "1/2", "0"], ["-1/2", "0", "1/2", "0"], ["1/6", "2/3", "1/6", "0"]]);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the motion's continuity in time beside the curve's: keyed timing keeps G1 joints G1 in time, constant speed makes them C1", async () => {
  const p = await page(env, "");
  await paused(p);
  await p.check("[data-overlay=continuity]");
  const badges = async () => {
    await pixels(p);
    return p.evaluate(() => window.inbetween.overlays.badges.map((b) => ({ joint: b.joint, cls: b.class, inTime: !!b.inTime, x: b.x, y: b.y })));
  };
  // The default scene: centripetal Catmull-Rom, keyed speed.
  let all = await badges();
  const want = await p.evaluate(() => window.inbetween.store.animation.motionContinuity().filter((j) => j.joint >= 0).map((j) => [j.joint, j.class]));
  const inTime = all.filter((b) => b.inTime);
  assert.deepEqual(inTime.map((b) => [b.joint, b.cls]), want, "one outlined badge per joint, the core's class");
  assert.ok(inTime.every((b) => b.cls === "G1"), "keyed: the speed jumps where the parameter speed does");
  await p.selectOption("#speed", "constant");
  all = await badges();
  assert.ok(all.filter((b) => b.inTime).every((b) => b.cls === "C1"), "constant speed: the velocity is continuous across the G1 joints");
  assert.ok(all.filter((b) => !b.inTime).every((b) => b.cls === "G1"), "the curve's own badges are unchanged");
  // Hovering one says what it is.
  const b = all.find((x) => x.inTime);
  const at = await p.evaluate(([x, y]) => {
    const { view } = window.inbetween;
    const r = view.canvas.getBoundingClientRect();
    const [sx, sy] = view.toScreen(x, y);
    return [r.left + sx, r.top + sy];
  }, [b.x, b.y]);
  await p.mouse.move(at[0], at[1]);
  assert.match(await p.textContent("#tip"), new RegExp(`^joint ${b.joint}, passed at [\\d.]+ s: C1 in time\\njump in position: .*\\nin velocity: .*\\nin acceleration: `));
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("de Casteljau as Pomax draws it: labelled points, the segment's own t : 1 − t, and the two halves of split", async () => {
  const p = await page(env, "");
  await paused(p);
  await p.evaluate(() => {
    const { store } = window.inbetween;
    store.commit({ ...store.scene, kind: "bezier", closed: false, keyTimes: null,
      keys: [{ x: 100, y: 400, angle: 0, scale: 1 }, { x: 400, y: 200, angle: 0, scale: 1 }, { x: 800, y: 420, angle: 0, scale: 1 }],
      handles: [[[150, 200], [300, 150]], [[500, 250], [700, 500]]] });
  });
  await p.check("[data-overlay=decasteljau]");
  await p.fill("#u", "0.75");
  await p.dispatchEvent("#u", "input");
  await pixels(p);
  const { labels, ratio } = await p.evaluate(() => window.inbetween.overlays.decasteljauLabels);
  assert.deepEqual(labels, ["P₀", "P₁", "P₂", "P₃", "P₀₁", "P₁₂", "P₂₃", "P₀₁₂", "P₁₂₃", "P₀₁₂₃"]);
  assert.equal(ratio, "segment 2: t : 1 − t = 0.50 : 0.50", "u = 0.75 is t = 0.5 of the second of two segments");
  // The traced point is where both halves of split meet.
  const [q, halves] = await p.evaluate(() => [window.inbetween.overlays.decasteljauPoint, window.inbetween.store.curve.split(0.75).map((h) => [...h])]);
  assert.deepEqual([halves[0][6], halves[0][7]], q);
  assert.deepEqual([halves[1][0], halves[1][1]], q);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});
