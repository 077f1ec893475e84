// End-to-end tests of the playground's editing, timing and keeping of work.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { writeFileSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { open, page, shot, screen, scene, freshPage, dragCost, waitFrames } from "./browser.mjs";
import { STEPS } from "../../www/js/tour.js";

let env;
before(async () => (env = await open()));
after(() => env?.close());

const exported = (p) => p.evaluate(() => JSON.stringify(window.inbetween.store.animation.keyTimes) + JSON.stringify(window.inbetween.store.curve.toBezier()));
/** A fresh page with no saved scene. */
const fresh = (opts) => freshPage(env, opts);

test("add, move and delete a key change the curve, and undo and redo walk back", async () => {
  const p = await fresh();
  const before = await scene(p);
  const bez0 = await exported(p);
  /** The scene file the Export button offers. */
  const download = async () => {
    const [d] = await Promise.all([p.waitForEvent("download"), p.click("#export")]);
    const chunks = [];
    for await (const c of await d.createReadStream()) chunks.push(c);
    await p.evaluate(() => window.scrollTo(0, 0)); // the button is below the fold
    return JSON.parse(Buffer.concat(chunks).toString("utf8"));
  };
  const file0 = await download();
  assert.equal(file0.format, "inbetween-scene");
  assert.equal(file0.version, 1);
  assert.equal(file0.animation.path.points.length, before.keys.length);

  // Click far from the curve: a new last key.
  const [ax, ay] = await screen(p, 900, 560);
  await p.mouse.click(ax, ay);
  let s = await scene(p);
  assert.equal(s.keys.length, before.keys.length + 1);
  assert.deepEqual([Math.round(s.keys.at(-1).x), Math.round(s.keys.at(-1).y)], [900, 560]);
  assert.notEqual(await exported(p), bez0);
  const file1 = await download();
  assert.equal(file1.animation.path.points.length, before.keys.length + 1);
  assert.deepEqual(file1.animation.path.points.at(-1).map(Math.round), [900, 560]);
  // Export then import gives an equal scene.
  const edited = await scene(p);
  const dir0 = mkdtempSync(join(tmpdir(), "inbetween-"));
  writeFileSync(join(dir0, "round.json"), JSON.stringify(file1));
  await p.evaluate(() => window.inbetween.store.commit({ ...window.inbetween.store.scene, kind: "linear" }));
  await p.setInputFiles("#import", join(dir0, "round.json"));
  await p.waitForFunction(() => window.inbetween.store.scene.kind === "catmull-rom");
  assert.deepEqual(await scene(p), edited, "export then import gives an equal scene");
  await p.keyboard.press(process.platform === "darwin" ? "Meta+z" : "Control+z"); // undo the import
  await p.keyboard.press(process.platform === "darwin" ? "Meta+z" : "Control+z"); // and the kind switch
  // The SVG file's path, parsed back, is the curve's Bézier points.
  const [svgDownload] = await Promise.all([p.waitForEvent("download"), p.click("#export-svg")]);
  const svgChunks = [];
  for await (const c of await svgDownload.createReadStream()) svgChunks.push(c);
  await p.evaluate(() => window.scrollTo(0, 0));
  const svg = Buffer.concat(svgChunks).toString("utf8");
  const d = svg.match(/ d="([^"]+)"/)[1];
  const nums = d.split(/[ MCZ]+/).filter(Boolean).map(Number);
  const bez = await p.evaluate(() => [...window.inbetween.store.curve.toBezier()]);
  assert.deepEqual(nums, bez);
  assert.match(d, /^M\S+ \S+( C(\S+ ){5}\S+)+ Z$/, "closed: ends in Z");
  await shot(p, "edit-add-key");

  // Click on the curve: inserted into that segment.
  const onCurve = await p.evaluate(() => [...window.inbetween.store.curve.pointAt(0.05)]);
  const [cx, cy] = await screen(p, onCurve[0], onCurve[1]);
  await p.mouse.click(cx, cy);
  s = await scene(p);
  assert.equal(s.keys.length, before.keys.length + 2);
  assert.ok(Math.hypot(s.keys[1].x - onCurve[0], s.keys[1].y - onCurve[1]) < 2, "inserted as key 1, in segment 0");

  // Drag key 3 to a new place; the pixels there become ink.
  const k = s.keys[3];
  const [kx, ky] = await screen(p, k.x, k.y);
  const [tx, ty] = await screen(p, k.x + 60, k.y + 70);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.mouse.move((kx + tx) / 2, (ky + ty) / 2, { steps: 3 });
  await p.mouse.move(tx, ty, { steps: 3 });
  await p.mouse.up();
  s = await scene(p);
  assert.ok(Math.abs(s.keys[3].x - (k.x + 60)) < 1 && Math.abs(s.keys[3].y - (k.y + 70)) < 1);
  await waitFrames(p);
  const inked = await p.evaluate(([x, y]) => {
    const { view } = window.inbetween;
    const [sx, sy] = view.toScreen(x, y);
    return view.ctx.getImageData(Math.round(sx * view.dpr), Math.round(sy * view.dpr), 1, 1).data[3] > 0;
  }, [k.x + 60, k.y + 70]);
  assert.ok(inked, "the moved key is drawn where it was dropped");

  // Delete the selected key (3) with the keyboard.
  await p.focus("#stage");
  await p.keyboard.press("Delete");
  s = await scene(p);
  assert.equal(s.keys.length, before.keys.length + 1);

  // Undo three times (delete, drag, insert), then redo once.
  const mod = process.platform === "darwin" ? "Meta" : "Control";
  for (let i = 0; i < 3; i++) await p.keyboard.press(`${mod}+z`);
  s = await scene(p);
  assert.equal(s.keys.length, before.keys.length + 1, "back to after the first add");
  await p.keyboard.press(`${mod}+Shift+z`);
  s = await scene(p);
  assert.equal(s.keys.length, before.keys.length + 2);
  // Arrow keys nudge the selected key.
  await p.evaluate(() => (window.inbetween.store.selected = 0));
  const x0 = (await scene(p)).keys[0].x;
  await p.keyboard.press("Shift+ArrowRight");
  const x1 = (await scene(p)).keys[0].x;
  assert.ok(x1 > x0, "nudged right");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("every kind draws, keeps the keys, and the closed toggle opens the loop", async () => {
  const p = await fresh();
  const keys = (await scene(p)).keys.map((k) => [k.x, k.y]);
  for (const kind of ["linear", "hermite", "bezier", "bspline", "natural", "catmull-rom"]) {
    await p.selectOption("#kind", kind);
    const s = await scene(p);
    assert.equal(s.kind, kind);
    assert.deepEqual(s.keys.map((k) => [k.x, k.y]), keys, `${kind} keeps the keys`);
    await waitFrames(p);
    await shot(p, `kind-${kind}`);
  }
  // Bezier from Catmull-Rom keeps the shape exactly: the same Bézier points.
  await p.selectOption("#alpha", "0");
  const crBez = await p.evaluate(() => [...window.inbetween.store.curve.toBezier()]);
  await p.selectOption("#kind", "bezier");
  const bez = await p.evaluate(() => [...window.inbetween.store.curve.toBezier()]);
  assert.equal(bez.length, crBez.length);
  bez.forEach((v, i) => assert.ok(Math.abs(v - crBez[i]) < 1e-9));
  await p.selectOption("#kind", "catmull-rom");
  await p.uncheck("#closed");
  assert.equal(await p.evaluate(() => window.inbetween.store.curve.closed), false);
  await waitFrames(p);
  await shot(p, "open-curve");
  await p.check("#closed");
  assert.equal(await p.evaluate(() => window.inbetween.store.curve.closed), true);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("scrubbing puts the object where Animation.positionAt says; retiming a key moves it", async () => {
  const p = await fresh();
  const box = await p.locator("#track").boundingBox();
  await p.mouse.click(box.x + box.width * 0.4, box.y + box.height / 2);
  await waitFrames(p);
  const r = await p.evaluate(() => {
    const { store, object } = window.inbetween;
    const q = store.animation.positionAt(store.time);
    return { playing: store.playing, time: store.time, duration: store.scene.duration, q: [...q], object };
  });
  assert.equal(r.playing, false, "scrubbing pauses");
  assert.ok(Math.abs(r.time - 0.4 * r.duration) < 0.05 * r.duration);
  assert.ok(Math.hypot(r.object.x - r.q[0], r.object.y - r.q[1]) < 1e-9);
  await shot(p, "scrubbed");

  // Drag the third key-time mark to the right: key times change, strictly increasing.
  const mark = p.locator(".mark:not(.fixed)").nth(1);
  const mb = await mark.boundingBox();
  await p.mouse.move(mb.x + mb.width / 2, mb.y + mb.height / 2);
  await p.mouse.down();
  await p.mouse.move(mb.x + 40, mb.y + mb.height / 2, { steps: 4 });
  await p.mouse.up();
  const kt = await p.evaluate(() => [...window.inbetween.store.animation.keyTimes]);
  const even = await p.evaluate(() => window.inbetween.store.scene.duration / window.inbetween.store.curve.segmentCount);
  assert.ok(kt[2] > 2 * even + 0.05, `retimed: ${kt}`);
  for (let i = 1; i < kt.length; i++) assert.ok(kt[i] > kt[i - 1]);

  // Space plays again.
  await p.focus("#stage");
  await p.keyboard.press(" ");
  assert.equal(await p.evaluate(() => window.inbetween.store.playing), true);
  // Speed, ease, loop and orient controls reach the animation.
  await p.selectOption("#speed", "constant");
  await p.selectOption("#ease", JSON.stringify("cubic-in-out"));
  assert.match(await p.inputValue("#ease-css"), /^linear\(0 0%, .* 1 100%\)$/);
  await p.selectOption("#ease", JSON.stringify({ cubicBezier: [0.25, 0.1, 0.25, 1] }));
  assert.equal(await p.inputValue("#ease-css"), "cubic-bezier(0.25, 0.1, 0.25, 1)");
  await p.selectOption("#ease", JSON.stringify("cubic-in-out"));
  await p.selectOption("#loop", "pingpong");
  const spec = await p.evaluate(() => window.inbetween.store.scene);
  assert.equal(spec.speed, "constant");
  assert.equal(spec.ease, "cubic-in-out");
  assert.equal(spec.loop, "pingpong");
  await p.click("summary");
  await shot(p, "ease-gallery");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the scene survives a reload, imports a valid file, rejects a broken one, and shares a link", async () => {
  const p = await fresh();
  const [ax, ay] = await screen(p, 880, 540);
  await p.mouse.click(ax, ay);
  const edited = await scene(p);
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.deepEqual((await scene(p)).keys, edited.keys, "autosaved and restored");

  const dir = mkdtempSync(join(tmpdir(), "inbetween-"));
  const good = join(dir, "good.json");
  const doc = {
    format: "inbetween-scene",
    version: 1,
    animation: { path: { kind: "natural", points: [[100, 100], [300, 400], [600, 150]] }, duration: 3, loop: "repeat" },
  };
  writeFileSync(good, JSON.stringify(doc));
  await p.setInputFiles("#import", good);
  await p.waitForFunction(() => window.inbetween.store.scene.kind === "natural");
  assert.equal((await scene(p)).keys.length, 3);

  for (const [name, text, why] of [
    ["broken.json", "{ not json", /not JSON/],
    ["version.json", JSON.stringify({ ...doc, version: 99 }), /version: must be 1/],
    ["range.json", JSON.stringify({ ...doc, animation: { ...doc.animation, duration: -1 } }), /duration: must be > 0/],
    ["long.json", " ".repeat(300 * 1024), /larger than 256 KB/],
    // Valid, but its canonical document passes the one size limit.
    ["big.json", JSON.stringify({ ...doc, animation: { ...doc.animation, path: { kind: "natural",
      points: Array.from({ length: 7000 }, (_, i) => [i + 0.123456789012, 300 + Math.sin(i) * 100]) } } }, null, 1), /larger than 256 KB/],
  ]) {
    const f = join(dir, name);
    writeFileSync(f, text);
    const beforeImport = await scene(p);
    await p.evaluate(() => (document.getElementById("status").textContent = ""));
    await p.setInputFiles("#import", f);
    await p.waitForFunction(() => document.getElementById("status").textContent.includes("Import failed"));
    assert.match(await p.textContent("#status"), why, name);
    assert.deepEqual(await scene(p), beforeImport, `${name} leaves the scene untouched`);
  }
  await shot(p, "import-error");

  // The share link carries the scene to a fresh page.
  await p.click("#share");
  const url = await p.inputValue("#share-url");
  assert.match(url, /#scene=/);
  const q = await page(env, url.slice(env.url.length));
  assert.equal(await q.evaluate(() => window.inbetween.store.scene.kind), "natural");
  assert.deepEqual(await scene(q), await scene(p));
  await q.context().close();

  // Reset brings back the default scene, and undo brings the imported one back.
  await p.click("#reset");
  assert.equal((await scene(p)).kind, "catmull-rom");
  await p.click("#undo");
  assert.equal((await scene(p)).kind, "natural");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("dragging a key of a 1,000-key curve redraws every frame (the costs: bench/interaction.mjs)", async () => {
  const p = await fresh();
  const before = await p.evaluate(() => window.inbetween.store.curve.toBezier().length);
  const cost = await dragCost(p, 1000);
  assert.ok(cost.frames >= 50, `${cost.frames} frames recorded over 60 moves`);
  const after = await scene(p);
  assert.equal(after.keys.length, 1000);
  // Keys lie closer than a pixel: one of those under the pointer followed it.
  const moved = Math.max(...after.keys.map((k, i) => k.x - (40 + (880 * i) / 999)));
  assert.ok(moved > 10, `a key followed the pointer (moved ${moved})`);
  assert.ok(before > 0);
  await shot(p, "drag-1000-keys");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("a corrupted saved scene and a broken share link are reported and replaced by the default", async () => {
  const p = await page(env, "");
  await p.evaluate(() => localStorage.setItem("inbetween.scene", "{{{ corrupted"));
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.match(await p.textContent("#status"), /saved scene could not be read/);
  assert.equal((await scene(p)).keys.length, 7);
  const q = await page(env, "#scene=%%%notbase64");
  assert.match(await q.textContent("#status"), /link's scene could not be read/);
  assert.equal((await scene(q)).keys.length, 7);
  assert.deepEqual(p.errors, []);
  assert.deepEqual(q.errors, []);
  await p.context().close();
  await q.context().close();
});

test("the page has a strict Content-Security-Policy and renders scene text as text", async () => {
  const p = await page(env, "");
  const csp = await p.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  assert.match(csp, /default-src 'self'/);
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'(;|$)/);
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'/);
  // A shared scene whose title carries markup: shown as text, no element made from it.
  const title = '<img src=x onerror="window.pwned=1"><b>bold</b>';
  const url = await p.evaluate((title) => {
    const doc = {
      format: "inbetween-scene",
      version: 1,
      title,
      animation: { path: { kind: "linear", points: [[100, 100], [800, 500]] }, duration: 2 },
    };
    const bytes = new TextEncoder().encode(JSON.stringify(doc));
    let bin = "";
    for (const b of bytes) bin += String.fromCharCode(b);
    return "#scene=" + btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
  }, title);
  const q = await page(env, url);
  assert.equal(await q.textContent("#title"), title);
  assert.equal(await q.evaluate(() => document.querySelectorAll("#title *").length), 0);
  assert.equal(await q.evaluate(() => window.pwned), undefined);
  assert.deepEqual(p.errors, []);
  assert.deepEqual(q.errors, []);
  await p.context().close();
  await q.context().close();
});

test("with an injected clock, 24 simulated hours show no drift and no growth of memory", async () => {
  const init = () => {
    window.inbetweenClock = { ms: 0, now() { return this.ms; } };
  };
  const p = await page(env, "", { init });
  await p.evaluate(() => localStorage.clear());
  const step = async (ms) =>
    p.evaluate((ms) => new Promise((done) => {
      window.inbetweenClock.ms += ms;
      const f0 = window.inbetween.frames;
      const tick = () => (window.inbetween.frames > f0 ? done() : requestAnimationFrame(tick));
      requestAnimationFrame(tick);
    }), ms);
  const check = () => p.evaluate(() => {
    const { store, object, clock } = window.inbetween;
    const q = store.animation.positionAt(clock.ms / 1000);
    return {
      drift: Math.hypot(object.x - q[0], object.y - q[1]),
      lag: Math.abs(store.time - clock.ms / 1000),
      heap: performance.memory?.usedJSHeapSize ?? 0,
    };
  });
  await step(16);
  const start = await check();
  let worst = 0;
  const frames = 300;
  for (let k = 0; k < frames; k++) {
    await step((24 * 3600 * 1000) / frames + 0.37); // an awkward step: not a multiple of the duration
    const c = await check();
    worst = Math.max(worst, c.drift);
    assert.ok(c.lag < 1e-6, `time lags the clock by ${c.lag} s`);
  }
  const end = await check();
  console.log(`24 h: worst drift ${worst.toExponential(2)} px, JS heap ${start.heap} → ${end.heap} bytes`);
  assert.ok(worst < 1e-6, `object drifted ${worst} px from Animation.positionAt`);
  if (start.heap) assert.ok(end.heap < start.heap + 8 * 1024 * 1024, "JS heap grew by more than 8 MB");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the Export menu: every format downloads a file that holds what its note says", async () => {
  const p = await fresh();
  const take = async (id) => {
    const [d] = await Promise.all([p.waitForEvent("download"), p.click(`#${id}`)]);
    const chunks = [];
    for await (const c of await d.createReadStream()) chunks.push(c);
    return { name: d.suggestedFilename(), text: Buffer.concat(chunks).toString("utf8") };
  };
  const notes = await p.$$eval("#export-menu li", (rows) => rows.map((r) => [r.querySelector("button").id, r.querySelector(".note").textContent]));
  assert.deepEqual(notes.map(([id]) => id), ["export", "export-svg", "export-css", "export-wa", "export-gltf"]);
  assert.ok(notes.every(([, note]) => note.length > 20), "each has its note");
  const files = {};
  for (const [id] of notes) files[id] = await take(id);
  assert.equal(files.export.name, "scene.json");
  assert.equal(JSON.parse(files.export.text).format, "inbetween-scene");
  assert.match(files["export-svg"].text, /^<svg [^>]*>\n {2}<path d="M[-\d.]+ [-\d.]+ C/);
  // The CSS moves, turns and scales (the scale is a track of its own now).
  const css = files["export-css"].text;
  assert.equal(files["export-css"].name, "inbetween.css");
  assert.match(css, /@keyframes inbetween \{/);
  assert.match(css, /translate\([-\d.]+px, [-\d.]+px\) rotate\([-\d.]+rad\)/);
  assert.match(css, /@keyframes inbetween-scale \{[^}]*scale: [\d.]+/);
  // The Web Animations module imports, and loops for ever as the scene does.
  const dir = mkdtempSync(join(tmpdir(), "inbetween-wa-"));
  writeFileSync(join(dir, "a.mjs"), files["export-wa"].text);
  const wa = await import(join(dir, "a.mjs"));
  assert.equal(wa.options.iterations, Infinity);
  assert.equal(wa.options.duration, 6000);
  assert.ok(wa.keyframes.length > 10 && wa.keyframes.every((k) => k.offset >= 0 && k.offset <= 1));
  assert.ok(wa.keyframes.some((k) => "transform" in k) && wa.keyframes.some((k) => "scale" in k));
  // glTF: a node moved, turned and scaled.
  const gltf = JSON.parse(files["export-gltf"].text);
  assert.equal(gltf.asset.version, "2.0");
  assert.deepEqual(gltf.animations[0].channels.map((c) => c.target.path).sort(), ["rotation", "scale", "translation"]);
  // A format the core cannot make says why, and downloads nothing.
  await p.evaluate(() => {
    window.inbetween.store.animation.toGltf = () => {
      throw new Error("animation.path.points[3]: beyond float32");
    };
  });
  let downloaded = false;
  p.once("download", () => (downloaded = true));
  await p.click("#export-gltf");
  await p.waitForTimeout(300);
  assert.equal(await p.textContent("#status"), "glTF: animation.path.points[3]: beyond float32");
  assert.equal(downloaded, false);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the first-run hint: shown on a first visit, gone at the first edit, and never again", async () => {
  const p = await fresh();
  const shown = () => p.isVisible("#hint");
  assert.equal(await shown(), true);
  assert.match(await p.textContent("#hint"), /Click or tap to add a key.*drag.*knob/s);
  // It does not stand in the way: a click through it on the canvas still adds a key.
  const n = (await scene(p)).keys.length;
  const box = await p.locator("#hint").boundingBox();
  await p.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  assert.equal((await scene(p)).keys.length, n + 1);
  assert.equal(await shown(), false);
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.equal(await shown(), false, "not again after a reload");
  await p.context().close();
  // With storage refused it shows on each visit, until that visit's first edit.
  const init = () => {
    Storage.prototype.getItem = () => { throw new DOMException("refused", "SecurityError"); };
    Storage.prototype.setItem = () => { throw new DOMException("refused", "SecurityError"); };
  };
  const q = await page(env, "", { init });
  assert.equal(await q.isVisible("#hint"), true);
  await q.keyboard.press("Tab");
  await q.focus("#stage");
  await q.keyboard.press("Enter");
  await waitFrames(q, 2);
  assert.equal(await q.isVisible("#hint"), false);
  await q.context().close();
});

test("a click on empty canvas with a key selected deselects it and adds nothing", async () => {
  const p = await fresh();
  await p.click("#play"); // paused
  const s0 = await scene(p);
  const [kx, ky] = await screen(p, s0.keys[2].x, s0.keys[2].y);
  await p.mouse.click(kx, ky);
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), 2);
  const [ex, ey] = await screen(p, 60, 580);
  await p.mouse.click(ex, ey);
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), -1, "deselected");
  assert.deepEqual(await scene(p), s0, "no key added");
  assert.equal(await p.isDisabled("#key-angle"), true, "the key's fields are off");
  await p.mouse.click(ex, ey);
  assert.equal((await scene(p)).keys.length, s0.keys.length + 1, "with none selected, the click adds a key");
  // The key a click appended stays selected, and the next click appends another: a path is
  // laid out a click a key.
  const [fx, fy] = await screen(p, 300, 580);
  await p.mouse.click(fx, fy);
  assert.equal((await scene(p)).keys.length, s0.keys.length + 2, "a second click appends a second key");
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), s0.keys.length + 1);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the tour: Leave brings back the scene from before it, and each step has a link read once", async () => {
  const p = await fresh();
  await p.click("#play");
  const [ex, ey] = await screen(p, 900, 560);
  await p.mouse.click(ex, ey); // an edit of the person's own
  const mine = await scene(p);
  const onion = () => p.evaluate(() => window.inbetween.overlays.show.on.onion);
  assert.equal(await onion(), false);
  await p.click("#tour-start");
  await p.click("#tour-next");
  assert.equal(await p.textContent("#tour-title"), "A Hermite segment");
  assert.equal(await p.getAttribute("#tour-link", "href"), "#tour=2");
  assert.equal(await p.isVisible("#tour-leave"), true);
  await p.click("#tour-leave");
  assert.deepEqual(await scene(p), mine, "Leave brings back the scene from before the tour");
  assert.equal(await onion(), false, "and its overlays");
  assert.equal(await p.textContent("#tour-title"), "A guided tour");
  assert.equal(await p.isVisible("#tour-leave"), false);
  await p.keyboard.press("Control+z");
  assert.equal((await scene(p)).kind, "hermite", "Leave is one undoable edit");
  await p.keyboard.press("Control+Shift+z");
  assert.deepEqual(await scene(p), mine);

  // A link to step 6, opened over the saved scene: the saved one is kept for Recover, the
  // address is cleared, and Leave comes back to it.
  await p.goto(env.url + "#tour=6");
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.equal(await p.textContent("#tour-title"), "Catmull-Rom: through every key");
  assert.equal(await p.evaluate(() => location.hash), "");
  assert.equal(await p.textContent("#status"), "Opened step 6 of the tour from the link. Leave the tour (or Undo, or Recover) brings back the scene you had.");
  assert.equal(await p.evaluate(() => window.inbetween.overlays.show.on.ghost), true, "the step's overlays");
  assert.deepEqual(JSON.parse(await p.evaluate(() => localStorage.getItem("inbetween.recovery"))).text !== undefined, true);
  await p.click("#tour-leave");
  assert.deepEqual(await scene(p), mine);
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.equal(await p.textContent("#tour-title"), "A guided tour", "a reload does not reopen the link");
  assert.deepEqual(await scene(p), mine);
  // A step that is not one changes nothing and says so.
  await p.evaluate(() => (location.hash = "#tour=99"));
  await p.waitForFunction(() => document.getElementById("status").textContent.includes("tour step"));
  assert.equal(await p.textContent("#status"), `The link's tour step (99) is not one of 1 to ${STEPS.length}; the scene you had is unchanged.`);
  assert.deepEqual(await scene(p), mine);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the selected key's X and Y: typed, moved with its handles, clamped to the board, undoable", async () => {
  const p = await fresh();
  await p.click("#play");
  await p.evaluate(() => {
    const { store } = window.inbetween;
    store.commit({ ...store.scene, kind: "bezier", closed: false, keyTimes: null,
      keys: [{ x: 100, y: 400, angle: 0, scale: 1 }, { x: 400, y: 200, angle: 0, scale: 1 }, { x: 800, y: 420, angle: 0, scale: 1 }],
      handles: [[[150, 200], [300, 150]], [[500, 250], [700, 500]]] });
  });
  const s0 = await scene(p);
  const [kx, ky] = await screen(p, 400, 200);
  await p.mouse.click(kx, ky);
  assert.equal(await p.inputValue("#key-x"), "400");
  assert.equal(await p.inputValue("#key-y"), "200");
  await p.fill("#key-x", "412.5");
  await p.press("#key-x", "Enter");
  let s = await scene(p);
  assert.deepEqual([s.keys[1].x, s.keys[1].y], [412.5, 200]);
  assert.deepEqual(s.handles[0][1], [312.5, 150], "the key's in-handle moved with it");
  assert.deepEqual(s.handles[1][0], [512.5, 250], "and its out-handle");
  await p.fill("#key-y", "5000");
  await p.press("#key-y", "Enter");
  s = await scene(p);
  assert.equal(s.keys[1].y, 600, "clamped to the board");
  assert.equal(await p.textContent("#status"), "Y: must be between 0 and 600 px; set to 600 px.");
  await p.fill("#key-x", "");
  await p.press("#key-x", "Enter");
  assert.match(await p.textContent("#status"), /^X: must be a number from 0 to 960 px/);
  assert.equal(await p.inputValue("#key-x"), "412.5", "the field shows the value in force");
  await p.click("#undo");
  await p.click("#undo");
  assert.deepEqual(await scene(p), s0, "each typed move is one undoable edit");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("zoom and pan: Fit shows a scene in 0..1 units at a useful size, Ctrl+wheel zooms about the pointer, a middle drag pans, Board goes back, and editing still hits its keys", async () => {
  const p = await fresh();
  await p.click("#play");
  await p.evaluate(() => {
    const { store } = window.inbetween;
    store.commit({ ...store.scene, kind: "catmull-rom", closed: false, keyTimes: null,
      keys: [{ x: 0.1, y: 0.2, angle: 0, scale: 1 }, { x: 0.5, y: 0.9, angle: 0, scale: 1 }, { x: 0.9, y: 0.3, angle: 0, scale: 1 }] });
  });
  const spread = async () => {
    const a = await screen(p, 0.1, 0.2), b = await screen(p, 0.9, 0.3);
    return Math.hypot(b[0] - a[0], b[1] - a[1]);
  };
  assert.ok((await spread()) < 2, "at the board's scale the scene is a dot");
  const view0 = await p.evaluate(() => ({ scale: window.inbetween.view.scale }));
  await p.click("#zoom-fit");
  assert.ok((await spread()) > 400, `fitted, the keys are far apart on screen (${await spread()} px)`);
  // A drag of a key in the fitted view moves it in world units.
  const [kx, ky] = await screen(p, 0.5, 0.9);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.mouse.move(kx + 50, ky, { steps: 3 });
  await p.mouse.up();
  const k = (await scene(p)).keys[1];
  const scale = await p.evaluate(() => window.inbetween.view.scale);
  assert.ok(Math.abs(k.x - (0.5 + 50 / scale)) < 2 / scale && Math.abs(k.y - 0.9) < 2 / scale, `the key moved by 50 px of the view: ${k.x}, ${k.y}`);
  // Ctrl+wheel about a point keeps that point under the pointer.
  const r = await p.evaluate(() => { const b = document.getElementById("stage").getBoundingClientRect(); return [b.left + b.width / 3, b.top + b.height / 3]; });
  const before = await p.evaluate(([x, y]) => { const { view } = window.inbetween; const b = view.canvas.getBoundingClientRect(); return view.toWorld(x - b.left, y - b.top); }, r);
  await p.mouse.move(r[0], r[1]);
  await p.keyboard.down("Control");
  await p.mouse.wheel(0, -120);
  await p.keyboard.up("Control");
  const after = await p.evaluate(([x, y]) => { const { view } = window.inbetween; const b = view.canvas.getBoundingClientRect(); return [view.toWorld(x - b.left, y - b.top), view.scale]; }, r);
  assert.ok(after[1] > scale, "zoomed in");
  assert.ok(Math.hypot(after[0][0] - before[0], after[0][1] - before[1]) < 1e-9 * Math.max(1, Math.abs(before[0])), "the point under the pointer stays");
  // A middle drag pans by what the pointer moved.
  const c0 = await p.evaluate(() => ({ ...window.inbetween.view.center }));
  await p.mouse.down({ button: "middle" });
  await p.mouse.move(r[0] + 40, r[1] + 10, { steps: 2 });
  await p.mouse.up({ button: "middle" });
  const c1 = await p.evaluate(() => ({ ...window.inbetween.view.center }));
  const s1 = await p.evaluate(() => window.inbetween.view.scale);
  assert.ok(Math.abs(c0.x - c1.x - 40 / s1) < 1e-9 / s1 * 1e3 && Math.abs(c0.y - c1.y - 10 / s1) < 1e-6, "panned");
  assert.equal((await scene(p)).keys.length, 3, "no key added by zoom or pan");
  await p.click("#zoom-board");
  assert.equal(await p.evaluate(() => window.inbetween.view.scale), view0.scale, "Board goes back");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("review: a tour started by its button or a link keeps the scene from before it across a reload and a second link", async () => {
  const p = await fresh();
  await p.click("#play");
  const [ex, ey] = await screen(p, 900, 560);
  await p.mouse.click(ex, ey); // an edit of the person's own, saved
  const mine = await scene(p);
  const recovered = () => p.evaluate(() => JSON.parse(localStorage.getItem("inbetween.recovery") ?? "null")?.text ?? null);
  await p.click("#tour-start");
  assert.match(await p.textContent("#status"), /^Started the tour\. Leave the tour \(or Undo, or Recover\) brings back the scene you had\./);
  await p.click("#tour-next");
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  assert.equal(await p.isVisible("#recover"), true, "after a reload mid-tour, Recover is offered");
  assert.deepEqual(JSON.parse(await recovered()).animation.path.points.length, mine.keys.length, "and holds the scene from before the tour");
  // Into the tour by a link, then a second link: Recover still holds the scene from before.
  await p.click("#recover");
  await p.waitForFunction(() => window.inbetween.store.scene.keys.length === 8);
  assert.deepEqual(await scene(p), mine);
  await p.evaluate(() => (location.hash = "#tour=6"));
  await p.waitForFunction(() => document.getElementById("tour-title").textContent.startsWith("Catmull-Rom"));
  await p.click("#tour-next");
  await p.evaluate(() => (location.hash = "#tour=8"));
  await p.waitForFunction(() => document.getElementById("tour-title").textContent.startsWith("de Casteljau"));
  assert.equal(await p.textContent("#status"), "Opened step 8 of the tour from the link. Leave the tour brings back the scene you had before it.");
  assert.equal(JSON.parse(await recovered()).animation.path.points.length, mine.keys.length, "the second link kept Recover's scene");
  await p.click("#tour-leave");
  assert.deepEqual(await scene(p), mine);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("review: a scene that arrives tiny or far is fitted, Board stays Board through edits, Undo back to the board shows it, and a far scene's keys are dragged where they lie", async () => {
  const p = await fresh();
  await p.click("#play");
  const dir = mkdtempSync(join(tmpdir(), "inbetween-zoom-"));
  const open = async (name, points) => {
    const doc = { format: "inbetween-scene", version: 1, animation: { path: { kind: "catmull-rom", points }, duration: 3 } };
    writeFileSync(join(dir, name), JSON.stringify(doc));
    await p.setInputFiles("#import", join(dir, name));
    await p.waitForFunction((n) => document.getElementById("status").textContent.startsWith(`Imported ${n}`), name);
  };
  const zoom = () => p.evaluate(() => window.inbetween.view.zoom);
  // In 0..1 units: fitted on arrival.
  await open("unit.json", [[0.1, 0.2], [0.3, 0.8], [0.6, 0.3], [0.9, 0.7]]);
  assert.ok((await zoom()) > 100, `a scene in 0..1 units is fitted (zoom ${await zoom()})`);
  // Far: fitted; Board, then an edit: Board stays.
  await open("far.json", [[1e5, 1e5], [1e5 + 300, 1e5 + 200], [1e5 + 600, 1e5]]);
  const fitted = await p.evaluate(() => ({ ...window.inbetween.view.center }));
  assert.ok(Math.abs(fitted.x - (1e5 + 300)) < 1, "the far scene is fitted");
  // A drag of a far key moves it by the drag, not onto the board.
  const k = (await scene(p)).keys[1];
  const [kx, ky] = await screen(p, k.x, k.y);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.mouse.move(kx + 10, ky, { steps: 2 });
  await p.mouse.up();
  const moved = (await scene(p)).keys[1];
  const s = await p.evaluate(() => window.inbetween.view.scale);
  assert.ok(Math.abs(moved.x - (k.x + 10 / s)) < 1 / s && Math.abs(moved.y - k.y) < 1 / s, `dragged where it lies: ${moved.x}, ${moved.y}`);
  await p.click("#zoom-board");
  await p.selectOption("#loop", "pingpong");
  assert.equal(await zoom(), 1, "an edit after Board leaves the view alone");
  // Undo back through the import to the unit scene, then to the default: each is shown.
  await p.keyboard.press("Control+z"); // the loop
  await p.keyboard.press("Control+z"); // the drag
  await p.keyboard.press("Control+z"); // the far import: back to the unit scene, fitted
  assert.ok((await zoom()) > 100, "Undo back to the tiny scene fits it");
  await p.keyboard.press("Control+z"); // the unit import: the default scene, on the board
  assert.equal(await zoom(), 1, "Undo back to the default scene shows the board");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("review 3: a far scene's Enter key lands on its curve, its SVG's box holds it, and an opened scene starts with nothing selected", async () => {
  const p = await fresh();
  await p.click("#play");
  await p.keyboard.press("Tab");
  await p.focus("#stage");
  await p.keyboard.press("]");
  await p.keyboard.press("]");
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), 1);
  const dir = mkdtempSync(join(tmpdir(), "inbetween-far-"));
  const points = [[1e5, 1e5], [1e5 + 300, 1e5 + 200], [1e5 + 600, 1e5], [1e5 + 900, 1e5 + 300]];
  writeFileSync(join(dir, "far.json"), JSON.stringify({ format: "inbetween-scene", version: 1, animation: { path: { kind: "catmull-rom", points }, duration: 3 } }));
  await p.setInputFiles("#import", join(dir, "far.json"));
  await p.waitForFunction(() => document.getElementById("status").textContent.startsWith("Imported far.json"));
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), -1, "the opened scene has nothing selected");
  await p.focus("#stage");
  await p.keyboard.press("]");
  await p.keyboard.press("Enter");
  const k = (await scene(p)).keys[1];
  assert.ok(k.x > 1e5 && k.x < 1e5 + 300 && k.y > 1e5 - 100 && k.y < 1e5 + 300, `Enter's key is on the curve after key 0: ${k.x}, ${k.y}`);
  const [d] = await Promise.all([p.waitForEvent("download"), p.click("#export-svg")]);
  const chunks = [];
  for await (const c of await d.createReadStream()) chunks.push(c);
  const [x, y, w, h] = Buffer.concat(chunks).toString("utf8").match(/viewBox="([^"]+)"/)[1].split(" ").map(Number);
  assert.ok(x <= 1e5 && y <= 1e5 && x + w >= 1e5 + 900 && y + h >= 1e5 + 300, `the SVG's box holds the curve: ${[x, y, w, h]}`);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});
