// Touch on the stage: one finger adds and drags keys; two fingers pinch and pan the view
// together, and add, move and record nothing.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, scene, freshPage, screen, waitFrames, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

test("two fingers pinch and pan the stage; no key is added or moved, nothing recorded", async () => {
  const p = await freshPage(env, { width: 390, height: 844, touch: true });
  await p.evaluate(() => (window.inbetween.store.playing = false));
  const cdp = await p.context().newCDPSession(p);
  const touch = (type, points) => cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
  const before = await scene(p);
  const past = await p.evaluate(() => window.inbetween.store.history.past.length);
  const r = await p.locator("#stage").boundingBox();
  const [cx, cy] = [r.x + r.width / 2, r.y + r.height / 2];
  const view0 = await p.evaluate(() => ({ zoom: window.inbetween.view.zoom, center: { ...window.inbetween.view.center } }));
  // The world point under the fingers' midpoint before.
  const under0 = await p.evaluate(([x, y]) => window.inbetween.view.toWorld(x, y), [cx - r.x, cy - r.y]);
  // First finger, then the second: spread from 40 px apart to 120, the midpoint moving 30 px right.
  await touch("touchStart", [[cx - 20, cy]]);
  await touch("touchStart", [[cx - 20, cy], [cx + 20, cy]]);
  for (let i = 1; i <= 10; i++) {
    const half = 20 + 4 * i;
    const m = cx + 3 * i;
    await touch("touchMove", [[m - half, cy], [m + half, cy]]);
  }
  await touch("touchEnd", []);
  await waitFrames(p, 2);
  const view1 = await p.evaluate(() => ({ zoom: window.inbetween.view.zoom, center: { ...window.inbetween.view.center } }));
  assert.ok(Math.abs(view1.zoom / view0.zoom - 3) < 1e-6, `zoomed ${view1.zoom / view0.zoom}×`);
  // The world point that was under the midpoint is under the new midpoint.
  const [sx, sy] = await p.evaluate(([x, y]) => window.inbetween.view.toScreen(x, y), under0);
  assert.ok(Math.abs(sx - (cx + 30 - r.x)) < 1e-6 && Math.abs(sy - (cy - r.y)) < 1e-6, `${sx}, ${sy}`);
  assert.deepEqual(await scene(p), before, "no key added or moved");
  assert.equal(await p.evaluate(() => window.inbetween.store.history.past.length), past, "nothing recorded");
  await shot(p, "touch-pinched");
  // One finger still adds a key (a tap far from the curve, on the board).
  await p.click("#zoom-board");
  const [tx, ty] = await screen(p, 900, 560);
  await p.touchscreen.tap(tx, ty);
  assert.equal((await scene(p)).keys.length, before.keys.length + 1);
  assert.deepEqual(p.errors, []);
});
