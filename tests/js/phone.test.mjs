// The page at a phone's size: one column in working order (the stage, its timeline as wide as
// the screen, the tour's text, then the panel), keys a finger can hit, and nothing wider than
// the screen.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, scene, freshPage, screen, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

test("at 390 × 844: the stage, a full-width timeline, then the Learn panel; a finger's tap near a key selects it", async () => {
  const p = await freshPage(env, { width: 390, height: 844, touch: true });
  await p.evaluate(() => (window.inbetween.store.playing = false));
  const box = (sel) => p.locator(sel).first().boundingBox();
  const [stage, track, learn, curve, graph, view3d] = await Promise.all(["#stage", "#track", ".learn", "#kind", ".graph", ".view3d"].map(box));
  assert.ok(stage.y < track.y && track.y < learn.y && learn.y < curve.y && curve.y < graph.y && graph.y < view3d.y,
    JSON.stringify({ stage, track, learn, curve, graph }));
  assert.ok(track.width > 390 - 2 * 16, `the timeline's track is ${track.width} px wide`);
  // The tour's text is the screen after the stage, not below the whole panel.
  assert.ok(learn.y < 844 * 1.2, `the Learn panel starts at ${learn.y}`);
  const over = await p.evaluate(() => [...document.querySelectorAll("body *")].filter((e) => e.getBoundingClientRect().right > innerWidth + 1).map((e) => e.id || e.className || e.tagName));
  assert.deepEqual(over, []);
  // The 3D view's panels stack: three views one above another, labels apart.
  assert.equal(await p.evaluate(() => window.inbetween.view3d.canvas.clientWidth < 600), true);
  // A tap 15 px from a key (beyond the mouse's 11 px reach) selects it; nothing is added.
  const k = (await scene(p)).keys[3];
  const [x, y] = await screen(p, k.x, k.y);
  await p.touchscreen.tap(x + 15, y);
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), 3);
  assert.equal((await scene(p)).keys.length, 7);
  await shot(p, "phone-layout");
  assert.deepEqual(p.errors, []);
});
