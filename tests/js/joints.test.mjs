// A Bézier key's handle mode (mirrored, aligned, free): chosen in the panel, kept while a
// handle is dragged on the stage, shown by the continuity badge (the core's class at the
// joint), undoable, and kept by the saved scene.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, scene, freshPage, screen, waitFrames, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

/** The core's continuity class at joint `j` of the page's curve. */
const classAt = (p, j) => p.evaluate((j) => window.inbetween.store.curve.continuity().find((x) => x.joint === j)?.class, j);

/** Drag the page point (x, y) by (dx, dy). */
async function drag(p, [x, y], [dx, dy]) {
  await p.mouse.move(x, y);
  await p.mouse.down();
  await p.mouse.move(x + dx / 2, y + dy / 2);
  await p.mouse.move(x + dx, y + dy);
  await p.mouse.up();
  await waitFrames(p, 1);
}

test("a Bézier key's handles: mirrored keeps C1, aligned G1, free a corner, while dragged", async () => {
  const p = await freshPage(env);
  await p.evaluate(() => (window.inbetween.store.playing = false));
  await p.selectOption("#kind", "bezier");
  await p.check('[data-overlay="continuity"]');
  // Key 2 of the default loop: its in handle ends segment 1, its out handle starts segment 2.
  const k = (await scene(p)).keys[2];
  await p.mouse.click(...(await screen(p, k.x, k.y)));
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), 2);
  assert.equal(await p.isVisible("#key-joint"), true);
  assert.equal(await p.inputValue("#key-joint"), "free");

  for (const [mode, want] of [["mirrored", "C1"], ["aligned", "G1"], ["free", "C0"]]) {
    await p.selectOption("#key-joint", mode);
    const s0 = await scene(p);
    assert.equal(s0.keys[2].joint, mode === "free" ? undefined : mode);
    // Drag the out handle (segment 2's first inner point) off its line.
    const [hx, hy] = s0.handles[2][0];
    await drag(p, await screen(p, hx, hy), [25, 35]);
    const s = await scene(p);
    const key = s.keys[2];
    const out = s.handles[2][0];
    const inn = s.handles[1][1];
    const [a, b] = [[out[0] - key.x, out[1] - key.y], [inn[0] - key.x, inn[1] - key.y]];
    const cross = a[0] * b[1] - a[1] * b[0];
    const dot = a[0] * b[0] + a[1] * b[1];
    const [la, lb] = [Math.hypot(...a), Math.hypot(...b)];
    if (mode === "mirrored") assert.ok(Math.hypot(a[0] + b[0], a[1] + b[1]) < 1e-9 * la, JSON.stringify({ a, b }));
    if (mode === "aligned") {
      assert.ok(Math.abs(cross) < 1e-9 * la * lb && dot < 0, JSON.stringify({ a, b }));
      assert.ok(Math.abs(la - lb) > 1, "aligned keeps the two lengths apart");
    }
    if (mode === "free") assert.deepEqual(inn, s0.handles[1][1], "a free key's other handle stays");
    // The core's class at that joint, which the badge shows.
    assert.equal(await classAt(p, 2), want, mode);
  }
  await shot(p, "joints-free");
  // Each mode change and each drag was one undoable edit: back to the aligned drag's end.
  await p.click("#undo");
  await p.click("#undo");
  assert.equal((await scene(p)).keys[2].joint, "aligned");
  assert.equal(await classAt(p, 2), "G1");
  // The saved scene keeps the modes.
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.equal((await scene(p)).keys[2].joint, "aligned");
  assert.deepEqual(p.errors, []);
});

test("a split keeps the shape: the new key aligned, a mirrored neighbour aligned", async () => {
  const p = await freshPage(env);
  await p.evaluate(() => (window.inbetween.store.playing = false));
  await p.selectOption("#kind", "bezier");
  await p.evaluate(async () => {
    const { store } = window.inbetween;
    const { setJoint } = await import("./js/edits.js");
    store.commit(setJoint(store.scene, 1, "mirrored"));
  });
  assert.equal(await classAt(p, 1), "C1");
  // Click on segment 1 (from key 1 to key 2), in its middle: a new key there.
  const [x, y] = await p.evaluate(() => [...window.inbetween.store.curve.pointAt(1.5 / 7)]);
  await p.mouse.click(...(await screen(p, x, y)));
  const s = await scene(p);
  assert.equal(s.keys.length, 8);
  assert.equal(s.keys[2].joint, "aligned");
  assert.equal(s.keys[1].joint, "aligned");
  assert.equal(await classAt(p, 2), "G1");
  assert.deepEqual(p.errors, []);
});
