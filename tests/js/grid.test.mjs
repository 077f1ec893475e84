// The stage's grid: drawn when ticked; keys added and dragged snap to it (Alt: free), and the
// snapping stops at the board's edge as every placed key does.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, scene, freshPage, screen, waitFrames, shot } from "./browser.mjs";
import { GRID } from "../../www/js/draw.js";

let env;
before(async () => (env = await open()));
after(() => env?.close());

test("with the grid on, an added key and a dragged key land on grid points; Alt places freely", async () => {
  const p = await freshPage(env);
  await p.evaluate(() => (window.inbetween.store.playing = false));
  await p.check("#grid");
  await waitFrames(p, 2);
  const onGrid = (v) => Math.abs(v / GRID - Math.round(v / GRID)) < 1e-9;
  // A click far from the curve appends a key, snapped.
  await p.mouse.click(...(await screen(p, 903, 557)));
  let s = await scene(p);
  assert.deepEqual([s.keys.at(-1).x, s.keys.at(-1).y], [900, 560]);
  // Drag key 2 to an off-grid point: it lands on the nearest grid point.
  const k = s.keys[2];
  await p.mouse.move(...(await screen(p, k.x, k.y)));
  await p.mouse.down();
  await p.mouse.move(...(await screen(p, 611.3, 233.9)));
  await p.mouse.up();
  s = await scene(p);
  assert.deepEqual([s.keys[2].x, s.keys[2].y], [620, 240]);
  assert.ok([s.keys[2], s.keys.at(-1)].every((k) => onGrid(k.x) && onGrid(k.y)));
  // Alt held: where the pointer is.
  await p.keyboard.down("Alt");
  await p.mouse.move(...(await screen(p, 620, 240)));
  await p.mouse.down();
  await p.mouse.move(...(await screen(p, 631.5, 250.5)));
  await p.mouse.up();
  await p.keyboard.up("Alt");
  s = await scene(p);
  assert.ok(Math.abs(s.keys[2].x - 631.5) < 0.6 && Math.abs(s.keys[2].y - 250.5) < 0.6, JSON.stringify(s.keys[2]));
  await shot(p, "grid");
  // Off: no snapping.
  await p.uncheck("#grid");
  await p.mouse.move(...(await screen(p, s.keys[2].x, s.keys[2].y)));
  await p.mouse.down();
  await p.mouse.move(...(await screen(p, 611.3, 233.9)));
  await p.mouse.up();
  s = await scene(p);
  assert.ok(Math.abs(s.keys[2].x - 611.3) < 0.6 && Math.abs(s.keys[2].y - 233.9) < 0.6, JSON.stringify(s.keys[2]));
  assert.deepEqual(p.errors, []);
});
