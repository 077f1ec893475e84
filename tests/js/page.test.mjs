// End-to-end: the real page in headless Chromium.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, page, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

/** Whether the canvas is inked at world points (device pixels under each). */
export function inkAt(p, points) {
  return p.evaluate((points) => {
    const { view } = window.inbetween;
    const ctx = view.canvas.getContext("2d");
    return points.map(([x, y]) => {
      const [sx, sy] = view.toScreen(x, y);
      const d = ctx.getImageData(Math.round(sx * view.dpr), Math.round(sy * view.dpr), 1, 1).data;
      return d[3] > 0;
    });
  }, points);
}

for (const dpr of [1, 2]) {
  test(`the default scene draws its curve and animates (devicePixelRatio ${dpr})`, async () => {
    const p = await page(env, "", { dpr });
    const backing = await p.evaluate(() => {
      const c = window.inbetween.view.canvas;
      return [c.width, c.clientWidth];
    });
    assert.equal(backing[0], backing[1] * dpr, "the backing store follows devicePixelRatio");

    // Points of the curve, from the core, are inked on the canvas.
    const samples = await p.evaluate(() => {
      const s = window.inbetween.store.curve.sample(40);
      const out = [];
      for (let i = 0; i < s.length; i += 2) out.push([s[i], s[i + 1]]);
      return out;
    });
    const ink = await inkAt(p, samples);
    const inked = ink.filter(Boolean).length;
    assert.ok(inked >= samples.length - 2, `curve drawn at ${inked} of ${samples.length} sampled points`);
    const [blank] = await inkAt(p, [[480, 300]]);
    assert.equal(blank, false, "the middle of the loop is empty");

    // The object moves between two frames.
    const a = await p.evaluate(() => ({ ...window.inbetween.object, f: window.inbetween.frames }));
    await p.waitForFunction((f) => window.inbetween.frames > f + 3, a.f);
    const b = await p.evaluate(() => ({ ...window.inbetween.object }));
    assert.ok(Math.hypot(b.x - a.x, b.y - a.y) > 0.1, `object moved from ${a.x},${a.y} to ${b.x},${b.y}`);

    await shot(p, `default-scene-dpr${dpr}`);
    assert.deepEqual(p.errors, []);
    await p.context().close();
  });
}
