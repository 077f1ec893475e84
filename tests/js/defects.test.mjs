// End-to-end tests of issue 14's defects, one per defect, against the rules the page must
// follow (keeping work, staying in step). Each drives the page as a person does and checks
// what the person sees: the status line, the controls, the stage, the storage.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { writeFileSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { open, page, shot as screenshot, screen, scene } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

const MOD = process.platform === "darwin" ? "Meta" : "Control";
const LIMIT = 262144; // 256 KB, UTF-8, the scene document as exported
const BOARD = { width: 960, height: 600 };
const TMP = mkdtempSync(join(tmpdir(), "inbetween-defects-")); // files to import

// ---------------------------------------------------------------------------------------
// Helpers

/** Page errors (uncaught exceptions) are collected in `p.uncaught`; actions time out at 15 s. */
function prepare(p) {
  p.setDefaultTimeout(15000);
  p.uncaught = [];
  p.on("pageerror", (e) => p.uncaught.push(String(e)));
  return p;
}

const ready = (p) => p.waitForFunction(() => window.inbetween?.frames > 2, null, { timeout: 15000 });

async function openPage(path = "", opts = {}) {
  return prepare(await page(env, path, opts));
}

/** A page with no saved scene (a new browser context: empty storage), `init` run before the page's scripts. */
async function fresh(opts = {}) {
  return openPage("", opts);
}

/** Another tab in the same browser context (same localStorage) at `path`. */
async function tab(p, path = "") {
  const q = prepare(await p.context().newPage());
  await q.goto(env.url + path);
  await ready(q);
  return q;
}

async function reload(p) {
  await p.reload();
  await ready(p);
}

/** Resolves true once `n` more frames were drawn, false if the loop stopped (3 s). */
async function advances(p, n = 5, timeout = 3000) {
  const f0 = await p.evaluate(() => window.inbetween.frames);
  const ok = await p
    .waitForFunction(([f0, n]) => window.inbetween.frames >= f0 + n, [f0, n], { timeout, polling: 50 })
    .then(() => true, () => false);
  return { ok, f0, f1: await p.evaluate(() => window.inbetween.frames) };
}

async function assertFramesAdvance(p, when) {
  const { ok, f0, f1 } = await advances(p);
  assert.ok(ok, `${when}: the frame loop stopped (window.inbetween.frames went from ${f0} to only ${f1} in 3 s)`);
}

const status = (p) => p.evaluate(() => {
  const s = document.getElementById("status");
  return { text: s.textContent.trim(), error: s.classList.contains("error") };
});
const clearStatus = (p) => p.evaluate(() => {
  const s = document.getElementById("status");
  s.textContent = "";
  s.className = "";
});
const stored = (p, key = "inbetween.scene") => p.evaluate((k) => localStorage.getItem(k), key);
const allStorage = (p) => p.evaluate(() => Object.fromEntries(Object.keys(localStorage).sort().map((k) => [k, localStorage.getItem(k)])));
const recovery = async (p) => {
  const r = await stored(p, "inbetween.recovery");
  return r === null ? null : JSON.parse(r);
};
/** Visible: in the document, not hidden, and laid out. */
const shown = (p, sel) => p.evaluate((sel) => {
  const e = document.querySelector(sel);
  if (!e || e.hidden || e.closest("[hidden]")) return false;
  const r = e.getBoundingClientRect();
  return r.width > 0 && r.height > 0 && getComputedStyle(e).visibility !== "hidden";
}, sel);
const text = (p, sel) => p.evaluate((sel) => document.querySelector(sel)?.textContent.trim() ?? null, sel);

/** A share link's hash for a scene document. */
const link = (doc) => "#scene=" + Buffer.from(JSON.stringify(doc), "utf8").toString("base64url");

const doc = (animation, title) => ({ format: "inbetween-scene", version: 1, ...(title ? { title } : {}), animation });
const NATURAL = doc({ path: { kind: "natural", points: [[100, 100], [300, 400], [600, 150]] }, duration: 3, loop: "repeat" });

function file(name, content) {
  const f = join(TMP, name);
  writeFileSync(f, typeof content === "string" ? content : JSON.stringify(content));
  return f;
}

/** Scroll back to the stage (clicking in the panel below may have scrolled the page). */
const top = (p) => p.evaluate(() => window.scrollTo(0, 0));

/** A screenshot of the stage (scrolled to the top) or, with `sel`, of the page around that element. */
async function shot(p, name, sel) {
  if (sel) await p.evaluate((sel) => document.querySelector(sel)?.scrollIntoView({ block: "center" }), sel);
  else await top(p);
  return screenshot(p, name);
}

/** Click on the stage at a world point (on empty board: adds a key). */
async function clickWorld(p, x, y) {
  await top(p);
  const [sx, sy] = await screen(p, x, y);
  await p.mouse.click(sx, sy);
}

/** A click at world point (x, y) that adds a key there: with none selected (with one
 *  selected, a click off the curve deselects it instead). */
async function addAt(p, x, y) {
  await p.evaluate(() => (window.inbetween.store.selected = -1));
  await clickWorld(p, x, y);
}

/** Drag on the stage from world point a by (dx, dy) screen pixels, in steps. */
async function dragWorld(p, [x, y], [dx, dy], steps = 6) {
  await top(p);
  const [sx, sy] = await screen(p, x, y);
  await p.mouse.move(sx, sy);
  await p.mouse.down();
  await p.mouse.move(sx + dx / 2, sy + dy / 2, { steps });
  await p.mouse.move(sx + dx, sy + dy, { steps });
  await p.mouse.up();
}

/** The text of the file a click on `sel` offers for download, and its name. */
async function downloadOf(p, sel) {
  const [d] = await Promise.all([p.waitForEvent("download", { timeout: 20000 }), p.click(sel)]);
  const chunks = [];
  for await (const c of await d.createReadStream()) chunks.push(c);
  await p.evaluate(() => window.scrollTo(0, 0)); // the Scene panel is below the fold
  return { name: d.suggestedFilename(), text: Buffer.concat(chunks).toString("utf8") };
}

/** Type a value into a number field as a person does, and leave it (a change event). */
async function enter(p, sel, value) {
  await p.fill(sel, value);
  await p.press(sel, "Tab");
}

const num = async (p, sel) => Number(await p.inputValue(sel));

/** Largest difference between two arrays of numbers relative to the larger's magnitude. */
function relDiff(a, b) {
  assert.equal(a.length, b.length, `the Bézier forms have ${a.length} and ${b.length} numbers`);
  const size = Math.max(1, ...a.map(Math.abs), ...b.map(Math.abs));
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d / size;
}

const bezierOf = (p) => p.evaluate(() => [...window.inbetween.store.curve.toBezier()]);

/**
 * An init script recording what is drawn on the stage and the plot canvases, one frame per
 * canvas (a frame begins with a clearRect of the whole canvas): strokes and fills with their
 * path (points in canvas pixels, and as given), texts with where they are drawn.
 */
function recorder() {
  const IDS = new Set(["stage", "plot-motion", "plot-ease"]);
  const P = CanvasRenderingContext2D.prototype;
  const paths = new WeakMap();
  const rec = (window.__rec = {});
  const on = (ctx) => IDS.has(ctx.canvas?.id);
  const empty = () => ({ strokes: [], fills: [], texts: [] });
  const frameOf = (ctx) => (rec[ctx.canvas.id] ??= empty());
  const T = (ctx, x, y) => {
    const m = ctx.getTransform();
    return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
  };
  const mat = (ctx) => {
    const m = ctx.getTransform();
    return [m.a, m.b, m.c, m.d, m.e, m.f];
  };
  const pathOf = (ctx) => {
    let p = paths.get(ctx);
    if (!p) paths.set(ctx, (p = []));
    return p;
  };
  const wrap = (name, f) => {
    const orig = P[name];
    P[name] = function (...a) {
      if (on(this)) {
        try {
          f(this, ...a);
        } catch {
          // recording must never break the page
        }
      }
      return orig.apply(this, a);
    };
  };
  wrap("clearRect", (ctx, x, y, w, h) => {
    const [x0, y0] = T(ctx, x, y);
    const [x1, y1] = T(ctx, x + w, y + h);
    if (x0 <= 0.5 && y0 <= 0.5 && x1 >= ctx.canvas.width - 0.5 && y1 >= ctx.canvas.height - 0.5) rec[ctx.canvas.id] = empty();
  });
  wrap("beginPath", (ctx) => paths.set(ctx, []));
  wrap("moveTo", (ctx, x, y) => pathOf(ctx).push({ op: "M", p: T(ctx, x, y), raw: [x, y] }));
  wrap("lineTo", (ctx, x, y) => pathOf(ctx).push({ op: "L", p: T(ctx, x, y), raw: [x, y] }));
  wrap("bezierCurveTo", (ctx, a, b, c, d, x, y) => pathOf(ctx).push({ op: "C", p: T(ctx, x, y), raw: [x, y] }));
  wrap("closePath", (ctx) => pathOf(ctx).push({ op: "Z" }));
  wrap("arc", (ctx, x, y, r) => pathOf(ctx).push({ op: "A", p: T(ctx, x, y), raw: [x, y], r }));
  wrap("stroke", (ctx, path2d) => {
    if (path2d) return;
    const m = mat(ctx);
    frameOf(ctx).strokes.push({ path: pathOf(ctx).slice(), width: ctx.lineWidth * Math.hypot(m[0], m[1]), style: String(ctx.strokeStyle), alpha: ctx.globalAlpha });
  });
  wrap("fill", (ctx, a) => {
    if (a && typeof a === "object") return; // a Path2D
    frameOf(ctx).fills.push({ path: pathOf(ctx).slice(), m: mat(ctx), style: String(ctx.fillStyle), alpha: ctx.globalAlpha });
  });
  wrap("fillText", (ctx, t, x, y) => {
    const [sx, sy] = T(ctx, x, y);
    frameOf(ctx).texts.push({ text: String(t), x: sx, y: sy });
  });
}

/** Pause the playground at a fraction of the duration, by clicking on the timeline. */
async function scrubTo(p, f) {
  await top(p);
  const box = await p.locator("#track").boundingBox();
  await p.mouse.click(box.x + box.width * f, box.y + box.height / 2);
  assert.equal(await p.evaluate(() => window.inbetween.store.playing), false, "scrubbing pauses");
}

/** Resolves after `n` more frames, or after 3 s if the loop has stopped. */
const frames = (p, n = 3) => advances(p, n);

// The player (shadow DOM) ---------------------------------------------------------------

async function playerPage(path, { routes = [] } = {}) {
  const ctx = await env.browser.newContext({ viewport: { width: 1000, height: 1300 } });
  const p = prepare(await ctx.newPage());
  p.errors = [];
  p.on("console", (m) => m.type() === "error" && p.errors.push(m.text()));
  for (const [match, handler] of routes) await p.route(match, handler);
  await p.goto(env.url + path);
  return p;
}

/** The player's error paragraph: its text and whether a person can see it. */
const playerError = (p, id) => p.evaluate((id) => {
  const root = document.getElementById(id)?.shadowRoot;
  const e = root?.querySelector(".error");
  if (!e) return { text: null, visible: false };
  const r = e.getBoundingClientRect();
  const visible = !e.hidden && getComputedStyle(e).display !== "none" && r.width > 0 && r.height > 0;
  return { text: e.textContent.trim(), visible };
}, id);

const waitPlayerError = (p, id, timeout = 6000) => p
  .waitForFunction((id) => {
    const e = document.getElementById(id)?.shadowRoot?.querySelector(".error");
    return e && !e.hidden && e.textContent.trim() !== "";
  }, id, { timeout })
  .then(() => true, () => false);

// ---------------------------------------------------------------------------------------
// 1

test("defect 1: a broken share link writes nothing; a broken saved entry is kept in inbetween.recovery", async () => {
  const p = await fresh();
  assert.equal(await shown(p, "#recover"), false, "#recover is hidden while inbetween.recovery is empty");
  await addAt(p, 900, 560); // a new key
  const edited = await scene(p);
  assert.equal(edited.keys.length, 8);
  const before = await allStorage(p);
  assert.ok(before["inbetween.scene"], "the edit was autosaved");

  // The broken link in another tab.
  const q = await tab(p, "#scene=abc!!");
  const st = await status(q);
  assert.match(st.text, /^The link's scene could not be read/, "the broken link is reported in #status");
  assert.ok(st.error, "#status has class error");
  await frames(q, 5);
  await q.waitForTimeout(300);
  const afterLink = await allStorage(q);
  assert.equal(afterLink["inbetween.scene"], before["inbetween.scene"],
    "a broken link must write nothing: inbetween.scene was overwritten (the autosaved edit is gone)");
  assert.deepEqual(afterLink, before, "a broken link must write nothing to storage");
  assert.deepEqual((await scene(q)).keys, edited.keys, "the broken link's tab shows the saved scene, not the default");
  await shot(q, "defect-1-broken-link");
  // Opening / again: the edit is there.
  const r = await tab(p, "");
  assert.deepEqual((await scene(r)).keys, edited.keys, "opening / again shows the edit");
  await p.context().close();

  // A broken saved entry: kept in inbetween.recovery, offered by #recover.
  const garbage = "{ this was a scene ] \u00e9\u00e8 <b>not JSON</b>";
  const s = await openPage("");
  await s.evaluate((g) => {
    localStorage.clear();
    localStorage.setItem("inbetween.scene", g);
  }, garbage);
  await reload(s);
  const st2 = await status(s);
  assert.match(st2.text, /The saved scene could not be read/, "the broken saved entry is reported");
  assert.ok(st2.error, "#status has class error");
  const d = await scene(s);
  assert.equal(d.keys.length, 7, "the default scene is shown");
  assert.equal(d.kind, "catmull-rom");
  const rec = await recovery(s);
  assert.ok(rec, "inbetween.recovery must hold the unreadable saved text (it is empty)");
  assert.equal(rec.text, garbage, "inbetween.recovery.text is the broken entry's raw text");
  assert.equal(rec.reason, "unreadable");
  assert.ok([garbage, null].includes(await stored(s)), "inbetween.scene is not written until the person edits");
  assert.equal(await shown(s, "#recover"), true, "#recover is visible while inbetween.recovery holds something");
  assert.ok((await text(s, "#recover")).length > 3, "#recover says what it does");
  await shot(s, "defect-1-recover", "#recover");
  const got = await downloadOf(s, "#recover");
  assert.equal(got.name, "inbetween-recovered.json");
  assert.equal(got.text, garbage, "the download is the unreadable text, byte for byte");
  assert.equal((await recovery(s))?.text, garbage, "the slot stays after the download");
  // Across a reload it is still there; dismissing clears it.
  await reload(s);
  assert.equal((await recovery(s))?.text, garbage, "the recovered text survives a reload");
  assert.equal(await shown(s, "#recover"), true);
  await s.click("#recover-dismiss");
  assert.equal(await recovery(s), null, "#recover-dismiss clears inbetween.recovery");
  assert.equal(await shown(s, "#recover"), false, "#recover is hidden once the slot is empty");
  assert.deepEqual(s.uncaught, []);
  await s.context().close();
});

// 2

test("defect 2: Share link leaves the address alone, and a link is read once", async () => {
  const p = await fresh();
  await addAt(p, 900, 560);
  await p.click("#share");
  const url = await p.inputValue("#share-url");
  assert.match(url, /#scene=/, "#share-url holds the link");
  await shot(p, "defect-2-share", "#share-url");
  assert.equal(await p.evaluate(() => location.hash), "",
    `Share link must not change the address; it now reads ${(await p.evaluate(() => location.href)).slice(0, 60)}…`);
  // A further edit, then a reload: the newer autosave, not the link.
  await addAt(p, 60, 560);
  const newer = await scene(p);
  assert.equal(newer.keys.length, 9);
  await reload(p);
  assert.equal((await scene(p)).keys.length, 9, "a reload after Share link and an edit reopens the newer autosave");

  // Opening a link: read once, the address cleared; a reload after an edit keeps the edit.
  const q = await tab(p, link(NATURAL));
  assert.equal((await scene(q)).kind, "natural", "the link opens");
  assert.equal(await q.evaluate(() => location.hash), "", "the hash is consumed on load (cleared from the address)");
  await addAt(q, 900, 560);
  assert.equal((await scene(q)).keys.length, 4);
  await reload(q);
  const s = await scene(q);
  assert.equal(s.kind, "natural");
  assert.equal(s.keys.length, 4, "a reload never reopens the link over the newer autosave");
  assert.deepEqual(q.uncaught, []);
  await p.context().close();
});

// 3

test("defect 3: opening a valid share link is undoable, and the displaced scene is recoverable", async () => {
  const p = await fresh();
  await addAt(p, 900, 560);
  await reload(p);
  const mine = await scene(p); // the saved scene, as the page loads it
  const savedText = await stored(p);
  assert.equal(mine.keys.length, 8);
  await p.close();

  const q = await tab(p, link(NATURAL));
  assert.equal((await scene(q)).kind, "natural", "the link opens");
  await shot(q, "defect-3-link-opened");
  assert.equal(await q.isDisabled("#undo"), false, "after opening a link, Undo must be enabled: the scene it replaced is one Undo away");
  await q.click("#undo");
  assert.deepEqual(await scene(q), mine, "one Undo brings back the scene the page had, exactly");
  await q.click("#redo");
  assert.equal((await scene(q)).kind, "natural");
  const rec = await recovery(q);
  assert.ok(rec, "inbetween.recovery must keep the saved scene the link displaced (it is empty)");
  assert.equal(rec.reason, "link");
  assert.deepEqual(JSON.parse(rec.text), JSON.parse(savedText), "inbetween.recovery.text is the saved scene from before the link");

  // One edit over the link, a reload: Recover brings the old work back, undoably.
  await addAt(q, 900, 560);
  const overLink = await scene(q);
  assert.equal(overLink.keys.length, 4);
  await reload(q);
  assert.equal(await shown(q, "#recover"), true, "#recover is visible after the reload");
  await q.click("#recover");
  assert.deepEqual(await scene(q), mine, "Recover brings back the scene from before the link");
  assert.equal(await recovery(q), null, "the slot is cleared once recovered");
  assert.equal(await shown(q, "#recover"), false);
  await q.keyboard.press(`${MOD}+z`);
  assert.deepEqual((await scene(q)).keys, overLink.keys, "recovering is one undoable edit");
  assert.deepEqual(q.uncaught, []);
  await q.context().close();
});

// 4

test("defect 4: a full localStorage is reported (Not saved), retried, and recovers (Saved again.)", async () => {
  const init = () => {
    window.__full = false;
    const orig = Storage.prototype.setItem;
    Storage.prototype.setItem = function (k, v) {
      if (window.__full && String(k).startsWith("inbetween.")) {
        throw new DOMException("Failed to execute 'setItem' on 'Storage': the quota has been exceeded.", "QuotaExceededError");
      }
      return orig.call(this, k, v);
    };
  };
  const p = await fresh({ init });
  await addAt(p, 900, 560);
  const saveState = () => p.evaluate(() => document.getElementById("save-state")?.textContent.trim() ?? null);
  const savedPoints = async () => JSON.parse(await stored(p)).animation.path.points.length;
  assert.equal(await savedPoints(), 8, "with room, the edit is saved");

  await p.evaluate(() => (window.__full = true));
  await addAt(p, 60, 560);
  assert.equal((await scene(p)).keys.length, 9, "the edit stays on screen");
  const st = await status(p);
  await shot(p, "defect-4-not-saved");
  assert.match(st.text, /^Not saved:/, `a failed save must be reported in #status ("Not saved: …"); it reads ${JSON.stringify(st.text)}`);
  assert.ok(st.error, "#status has class error");
  assert.match(await saveState(), /^not saved$/i, "#save-state says not saved");
  assert.equal(await savedPoints(), 8, "(the storage really refused the save)");

  // Storage freed: the page keeps trying (every 5 s) and says so when it saves.
  await p.evaluate(() => (window.__full = false));
  const retried = await p
    .waitForFunction(() => document.getElementById("save-state")?.textContent.trim() === "saved", null, { timeout: 7000, polling: 100 })
    .then(() => true, () => false);
  assert.ok(retried, `within 7 s of freeing the storage, #save-state must say "saved" (it says ${JSON.stringify(await saveState())})`);
  assert.equal(await savedPoints(), 9, "the retry saved the edit");
  assert.match((await status(p)).text, /Saved again\./);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 5

test("defect 5: one 256 KB limit, enforced where written: every export and autosave loads back", async () => {
  const p = await fresh();
  /** A serpentine of n keys at integer coordinates (each key the same number of bytes). */
  const commitKeys = (n, jitter = false) => p.evaluate(([n, jitter]) => {
    const { store } = window.inbetween;
    const keys = Array.from({ length: n }, (_, i) => {
      const row = Math.floor(i / 800), j = i % 800;
      const x = row % 2 ? 899 - j : 100 + j;
      const e = jitter ? 0.123456789 * Math.sin(i) + 1e-7 : 0;
      return { x: x + e, y: 100 + 100 * row + e, angle: e, scale: 1 + e * e };
    });
    const ok = store.commit({ ...store.scene, kind: "catmull-rom", closed: false, keys, keyTimes: null, tangents: null, handles: null });
    return { ok, keys: store.scene.keys.length };
  }, [n, jitter]);
  const exportBytes = async () => Buffer.byteLength((await downloadOf(p, "#export")).text, "utf8");

  // Calibrate: bytes = a + c·keys.
  assert.equal((await commitKeys(100)).keys, 100);
  const s1 = await exportBytes();
  assert.equal((await commitKeys(200)).keys, 200);
  const s2 = await exportBytes();
  const c = (s2 - s1) / 100;
  const a = s1 - 100 * c;
  assert.ok(Number.isInteger(c) && c > 10, `bytes per key ${c}`);
  const n = Math.floor((LIMIT - a) / c);
  assert.ok(n > 1000 && n < 4800, `${n} keys reach the limit`);
  const big = await commitKeys(n);
  assert.equal(big.keys, n, `a scene of ${n} keys, exporting within 256 KB, is accepted`);
  const bytes = await exportBytes();
  assert.ok(bytes <= LIMIT && LIMIT - bytes < c, `the export is ${bytes} bytes, within one key of 262144`);

  // Adding a key by clicking would go over: refused, with the message.
  await clearStatus(p);
  await addAt(p, 930, 570);
  const keys = (await scene(p)).keys.length;
  await shot(p, "defect-5-refused");
  assert.equal(keys, n,
    `a click added key ${keys} although the scene then exports to about ${bytes + c} bytes, over 262144: the edit must be refused`);
  assert.match((await status(p)).text, /That edit would make the scene larger than 256 KB/);

  // What the page exports, its own import loads back; what it autosaves, a reload loads back.
  const exported = (await downloadOf(p, "#export")).text;
  assert.ok(Buffer.byteLength(exported, "utf8") <= LIMIT);
  await clearStatus(p);
  await p.setInputFiles("#import", file("defect-5-export.json", exported));
  await p.waitForFunction(() => /Import/.test(document.getElementById("status").textContent));
  assert.match((await status(p)).text, /^Imported/, "the page's own export imports back");
  await reload(p);
  assert.doesNotMatch((await status(p)).text, /could not be read/, "the autosave loads back");
  assert.equal((await scene(p)).keys.length, n);

  // A 3,500-key scene with long numbers: its document is over the limit, so not applied.
  await clearStatus(p);
  const r = await commitKeys(3500, true);
  assert.equal(r.keys, n, "a commit whose exported document would exceed 256 KB is not applied");
  assert.match((await status(p)).text, /That edit would make the scene larger than 256 KB/);
  await reload(p);
  assert.doesNotMatch((await status(p)).text, /could not be read/, "the autosave loads back");
  assert.equal((await scene(p)).keys.length, n);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 6

test("defect 6, a plot: a plot that cannot draw says so on its own canvas while the stage and the other plots go on", async () => {
  const p = await fresh();
  await p.evaluate(() => (window.inbetween.plots.error = "forced: this plot cannot draw"));
  await frames(p, 3);
  const r = await p.evaluate(async () => {
    const app = window.inbetween;
    const f0 = app.frames;
    const t0 = app.object.time;
    await new Promise((done) => setTimeout(done, 300));
    return { errors: app.drawErrors, frames: app.frames - f0, moved: app.object.time !== t0 };
  });
  // Each plot reports it; nothing else fails.
  const message = "forced: this plot cannot draw";
  assert.deepEqual(r.errors, { "blending functions plot": message, "motion plot": message, "ease plot": message });
  assert.ok(r.frames > 5 && r.moved, `the frame loop and the object go on (${JSON.stringify(r)})`);
  assert.equal(r.errors.stage, undefined);
  // The message is on the plot's canvas: its pixels are not blank.
  const inked = await p.evaluate(() => {
    const c = document.getElementById("plot-blend");
    const d = c.getContext("2d").getImageData(0, 0, c.width, Math.min(c.height, 30)).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) n += d[i] > 0;
    return n;
  });
  assert.ok(inked > 20, `the message is drawn on the plot (${inked} pixels)`);
  await shot(p, "defect-6-plot");
  await p.context().close();
});

test("defect 6: the frame loop survives a throwing part, reports it in drawErrors and on the stage", async () => {
  const p = await fresh({ init: recorder });
  const objectTime = () => p.evaluate(() => window.inbetween.object?.time);
  const drawErrors = () => p.evaluate(() => ({ ...(window.inbetween.drawErrors ?? {}) }));
  const stageTexts = () => p.evaluate(() => window.__rec.stage?.texts ?? []);

  // As in the issue: Duration 100000 s, then the onion skin.
  await enter(p, "#duration", "100000");
  await p.check("[data-overlay=onion]");
  await assertFramesAdvance(p, "Duration 100000 then Onion skin");
  const t0 = await objectTime();
  await p.waitForTimeout(200);
  assert.ok((await objectTime()) > t0, "the object keeps moving");

  // An imported scene of 3600 s, the longest the page keeps (an import's duration is held to
  // the Duration field's range): 43,200 frames at 12 fps, more than the onion skin draws.
  await p.setInputFiles("#import", file("defect-6-long.json",
    doc({ path: { kind: "natural", points: [[100, 300], [400, 120], [800, 400]] }, duration: 3600, loop: "repeat" })));
  await p.waitForFunction(() => window.inbetween.store.scene.kind === "natural" && window.inbetween.store.scene.duration === 3600);
  await assertFramesAdvance(p, "a 3600 s scene with the onion skin on");
  await frames(p, 3);
  let errs = await drawErrors();
  const onion = Object.keys(errs).find((k) => /onion/i.test(k));
  assert.ok(onion, `window.inbetween.drawErrors names the onion skin (it is ${JSON.stringify(errs)})`);
  assert.match(errs[onion], /fps/);
  let texts = await stageTexts();
  const line = texts.find((t) => /onion skin/i.test(t.text));
  assert.ok(line, `the onion skin's message is drawn on the stage (texts drawn: ${JSON.stringify(texts.map((t) => t.text))})`);
  assert.ok(line.x < 400 && line.y < 120, `the message is at the stage's top-left (${line.x}, ${line.y})`);
  const t1 = await objectTime();
  await p.waitForTimeout(200);
  assert.ok((await objectTime()) > t1, "the rest of the stage keeps drawing: the object moves");
  await shot(p, "defect-6-onion-error");
  await p.uncheck("[data-overlay=onion]");
  await frames(p, 3);
  assert.deepEqual(await drawErrors(), {}, "drawErrors lists only the parts failing in the last frame");

  // As in the issue: a key at x = 1e10, then adaptive subdivision.
  await p.setInputFiles("#import", file("defect-6-far.json",
    doc({ path: { kind: "natural", points: [[100, 300], [1e10, 120], [800, 400]] }, duration: 4, loop: "repeat" })));
  await p.waitForFunction(() => window.inbetween.store.scene.keys[1].x === 1e10);
  await p.check("[data-overlay=subdivision]");
  await assertFramesAdvance(p, "a key at x = 1e10 then Adaptive subdivision");
  await frames(p, 3);
  errs = await drawErrors();
  assert.ok(Object.keys(errs).some((k) => /subdivision/i.test(k)), `drawErrors names the subdivision overlay (${JSON.stringify(errs)})`);
  texts = await stageTexts();
  assert.ok(texts.some((t) => /subdivision/i.test(t.text)), "the subdivision overlay's message is drawn on the stage");
  await shot(p, "defect-6-subdivision-error");
  assert.deepEqual(p.uncaught, [], "no uncaught exception");
  await p.context().close();
});

// 7

test("defect 7: a control change the core rejects is reported and the control shows the state in force", async () => {
  const p = await fresh();
  const closedState = () => p.evaluate(() => ({
    box: document.getElementById("closed").checked,
    scene: window.inbetween.store.scene.closed,
    curve: window.inbetween.store.curve.closed,
  }));
  await p.click("#tour-start");
  await p.click("#tour-next");
  await p.click("#tour-next");
  const s = await scene(p);
  assert.equal(s.kind, "bezier", "tour step 3 is a Bézier");
  assert.equal(s.keys.length, 2, "of 2 keys");
  await clearStatus(p);
  await p.click("#closed");
  await frames(p, 2);
  let c = await closedState();
  let st = await status(p);
  await shot(p, "defect-7-bezier-closed");
  assert.deepEqual(p.uncaught, [], "ticking Closed on tour step 3 throws no uncaught exception");
  // Either the core takes it (the box, the scene and the curve all closed) or it refuses it
  // (all open, and the reason in #status).
  assert.ok(c.box === c.scene && c.scene === c.curve, `the Closed box shows the state in force (${JSON.stringify(c)})`);
  if (!c.scene) assert.match(st.text, /at least/, "a refused Closed says why");

  // Tour step 2 is a 2-key Hermite: closed, the core needs 3 points.
  await p.click("#tour-prev");
  if ((await scene(p)).kind !== "hermite") await p.click("#tour-prev");
  assert.equal((await scene(p)).kind, "hermite", "tour step 2 is a Hermite segment");
  assert.equal((await scene(p)).keys.length, 2);
  await clearStatus(p);
  await p.click("#closed");
  await frames(p, 2);
  c = await closedState();
  st = await status(p);
  await shot(p, "defect-7-closed-refused");
  assert.equal(c.box, false, "ticking Closed with 2 Hermite keys: the box must be unticked again, the state in force (it stays ticked)");
  assert.equal(c.scene, false);
  assert.match(st.text, /a closed curve needs at least 3 points/,
    `ticking Closed with 2 keys must say why in #status (it reads ${JSON.stringify(st.text)})`);
  assert.ok(st.error, "#status has class error");
  assert.deepEqual(p.uncaught, [], "no uncaught exception");
  await p.context().close();

  // The player's kind menu: a 3-key scene with clamped: false cannot be an unclamped B-spline.
  const q = await playerPage("players.html");
  await q.waitForFunction(() => document.getElementById("b").state);
  await q.evaluate((d) => document.getElementById("b").load(d),
    doc({ path: { kind: "natural", points: [[100, 300], [480, 120], [860, 400]], clamped: false }, duration: 3, loop: "repeat" }));
  await q.waitForFunction(() => document.getElementById("b").scene?.keys.length === 3);
  await q.locator("#b select[data-control=kind]").selectOption("bspline");
  await q.waitForTimeout(200);
  const menu = await q.locator("#b select[data-control=kind]").inputValue();
  const err = await playerError(q, "b");
  await shot(q, "defect-7-player-kind");
  assert.equal(menu, "natural", `the player's kind menu must show the kind in force (natural), it shows ${menu}`);
  assert.equal(await q.evaluate(() => document.getElementById("b").scene.kind), "natural");
  assert.ok(err.visible && /4 points/.test(err.text), `the reason is shown inside the player (${JSON.stringify(err)})`);
  assert.deepEqual(q.uncaught, [], "no uncaught exception in the player");
  await q.context().close();
});

// 8

test("defect 8: Undo/Redo are enabled exactly when there is something to undo/redo, and disabled ones look it", async () => {
  const p = await fresh();
  assert.equal(await p.isDisabled("#undo"), true, "nothing to undo on a fresh page");
  const k = (await scene(p)).keys[2];
  await dragWorld(p, [k.x, k.y], [50, 40]);
  const dragged = await scene(p);
  assert.ok(Math.hypot(dragged.keys[2].x - k.x, dragged.keys[2].y - k.y) > 20, "the key was dragged");
  await shot(p, "defect-8-after-drag");
  assert.equal(await p.isDisabled("#undo"), false, "after dragging a key, Undo must be enabled (it stays disabled)");
  await p.click("#undo");
  assert.deepEqual((await scene(p)).keys[2], k, "Undo puts the key back");
  assert.equal(await p.isDisabled("#redo"), false, "after Undo, Redo is enabled");
  assert.equal(await p.isDisabled("#undo"), true, "nothing left to undo");

  // Undo, then a drag: nothing to redo any more.
  await dragWorld(p, [k.x, k.y], [-40, 30]);
  const again = await scene(p);
  assert.ok(Math.hypot(again.keys[2].x - k.x, again.keys[2].y - k.y) > 20, "the key was dragged again");
  assert.equal(await p.isDisabled("#redo"), true, "after a drag that follows Undo, Redo must be disabled (it stays enabled)");
  assert.equal(await p.isDisabled("#undo"), false);
  // A key added by clicking enables Undo too.
  await p.click("#undo");
  await addAt(p, 900, 560);
  assert.equal(await p.isDisabled("#undo"), false, "after a key added by click, Undo is enabled");
  assert.equal(await p.isDisabled("#redo"), true, "after a key added by click, nothing to redo");

  // Disabled buttons look different: reduced opacity and cursor: not-allowed.
  const look = await p.evaluate(() => {
    const s = (id) => {
      const c = getComputedStyle(document.getElementById(id));
      return { disabled: document.getElementById(id).disabled, opacity: Number(c.opacity), cursor: c.cursor };
    };
    return { undo: s("undo"), redo: s("redo") };
  });
  assert.equal(look.redo.disabled, true);
  assert.equal(look.undo.disabled, false);
  assert.ok(look.redo.opacity < look.undo.opacity,
    `a disabled button has reduced opacity (disabled ${look.redo.opacity}, enabled ${look.undo.opacity})`);
  assert.equal(look.redo.cursor, "not-allowed", "a disabled button has cursor: not-allowed");
  assert.notEqual(look.undo.cursor, "not-allowed");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 9

test("defect 9: key-time marks follow a mouse drag, undoably, persistently; the timeline's keyboard", async () => {
  const p = await fresh();
  await p.click("#play"); // pause
  assert.equal(await p.evaluate(() => window.inbetween.store.playing), false);
  const kt = () => p.evaluate(() => [...window.inbetween.store.animation.keyTimes]);
  const d = await p.evaluate(() => window.inbetween.store.scene.duration);
  const kt0 = await kt();
  const marksBox = (await p.locator("#marks").boundingBox()) ?? (await p.locator("#track").boundingBox());
  const mb = await p.locator("#marks .mark").nth(2).boundingBox();
  const cx = mb.x + mb.width / 2, cy = mb.y + mb.height / 2;
  await p.mouse.move(cx, cy);
  await p.mouse.down();
  await p.mouse.move(cx + 100, cy, { steps: 10 });
  await p.mouse.up();
  const mb2 = await p.locator("#marks .mark").nth(2).boundingBox();
  const moved = mb2.x + mb2.width / 2 - cx;
  const kt1 = await kt();
  await shot(p, "defect-9-mark-dragged");
  assert.ok(Math.abs(moved - 100) < 6, `dragging mark 3 by 100 px must move it about 100 px (it moved ${moved.toFixed(1)} px)`);
  const want = kt0[2] + (100 / marksBox.width) * d;
  assert.ok(Math.abs(kt1[2] - want) < 0.05, `key time 3 is ${kt1[2].toFixed(3)} s, expected about ${want.toFixed(3)} s`);
  await p.keyboard.press(`${MOD}+z`);
  assert.ok(Math.abs((await kt())[2] - kt0[2]) < 1e-9, `Ctrl+Z undoes the retime (key time 3 is ${(await kt())[2]}, was ${kt0[2]})`);
  await p.keyboard.press(`${MOD}+Shift+z`);
  assert.ok(Math.abs((await kt())[2] - kt1[2]) < 1e-9, "redo retimes again");
  await reload(p);
  assert.ok(Math.abs((await kt())[2] - kt1[2]) < 1e-9, `the retime survives a reload (key time 3 is ${(await kt())[2]})`);

  // The keyboard: the timeline is one tab stop, the track; marks are reached by [ and ].
  const tabindex = await p.$$eval("#marks .mark", (ms) => ms.map((m) => m.getAttribute("tabindex")));
  assert.ok(tabindex.length > 2 && tabindex.every((t) => t === "-1"), `every mark has tabindex -1 (${tabindex})`);
  await p.click("#play"); // pause
  await p.focus("#track");
  const focus = () => p.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
  const time = () => p.evaluate(() => window.inbetween.store.time);
  await p.keyboard.press("Home");
  assert.ok(Math.abs(await time()) < 1e-9, "Home goes to 0");
  await p.keyboard.press("]");
  await p.keyboard.press("]");
  const k2 = await kt();
  assert.ok(Math.abs((await time()) - k2[2]) < 1e-6, `two presses of ] go to key time 3 (${k2[2]}), the time is ${await time()}`);
  assert.equal(await focus(), "track", "focus stays on #track");
  const current = await p.evaluate(() => [...document.querySelectorAll("#marks .mark")].map((m, i) => [i, m.getAttribute("aria-current")]).filter(([, a]) => a === "true").map(([i]) => i));
  assert.equal(current.length, 1, "one mark is current");
  const cb = await p.locator("#marks .mark").nth(current[0]).boundingBox();
  assert.ok(Math.abs(cb.x + cb.width / 2 - (marksBox.x + (k2[2] / d) * marksBox.width)) < 4, "the current mark is key time 3's");
  await p.keyboard.press("Shift+ArrowLeft"); // (the drag above left no room on the right)
  const k3 = await kt();
  assert.ok(Math.abs(k3[2] - (k2[2] - 0.01 * d)) < 1e-9, `Shift+← retimes the current mark by 1 % (${k2[2]} → ${k3[2]})`);
  assert.equal(await focus(), "track", "focus stays on #track after retiming");
  await p.keyboard.press(`${MOD}+z`);
  assert.ok(Math.abs((await kt())[2] - k2[2]) < 1e-9, "the keyboard retime is undoable");
  await p.keyboard.press("Escape");
  assert.equal(await p.locator('#marks .mark[aria-current="true"]').count(), 0, "Escape clears the current mark");
  assert.equal(await focus(), "track", "focus stays on #track");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 10

test("defect 10: loop once ends showing Play, and Play starts again from 0", async () => {
  const p = await fresh();
  await p.selectOption("#loop", "once");
  await enter(p, "#duration", "1.5");
  const d = (await scene(p)).duration;
  assert.equal(d, 1.5);
  if (!(await p.evaluate(() => window.inbetween.store.playing))) await p.click("#play");
  const ended = () => p
    .waitForFunction(() => document.getElementById("play").textContent.trim() === "Play", null, { timeout: 5000 })
    .then(() => true, () => false);
  const atEnd = await ended();
  await shot(p, "defect-10-end");
  assert.ok(atEnd, `at the end of a single run the button must show Play (it shows ${JSON.stringify(await text(p, "#play"))})`);
  assert.equal(await p.getAttribute("#play", "aria-pressed"), "false", "aria-pressed is false at the end");
  await p.click("#play");
  const t = await p.evaluate(() => ({ playing: window.inbetween.store.playing, time: window.inbetween.store.time }));
  assert.equal(t.playing, true, "Play plays again");
  assert.ok(t.time < d - 0.3, `Play starts again from 0 (the time is ${t.time} s of ${d})`);
  await p.waitForTimeout(150);
  assert.ok((await p.evaluate(() => window.inbetween.object.time)) > t.time, "the object moves again");
  assert.ok(await ended(), "and at the end shows Play again");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 11

test("defect 11: Duration and key Scale clamp to their limits visibly, and refuse what is not a number", async () => {
  const p = await fresh();
  const duration = async () => (await scene(p)).duration;
  const cases = [
    ["1e-5", 0.1, /Duration.*0\.1/],
    ["5000", 3600, /Duration.*3600/],
    ["4", 4, null],
    ["0", 0.1, /Duration.*0\.1/],
    ["-2", 0.1, /Duration.*0\.1/],
  ];
  for (const [typed, want, message] of cases) {
    await clearStatus(p);
    await enter(p, "#duration", typed);
    const got = await duration();
    assert.equal(got, want, `Duration ${typed}: the scene's duration must be ${want} (it is ${got})`);
    assert.equal(await num(p, "#duration"), want, `Duration ${typed}: the field shows the value in force`);
    if (message) assert.match((await status(p)).text, message, `Duration ${typed}: #status says it was clamped`);
  }
  await clearStatus(p);
  await enter(p, "#duration", "");
  assert.equal(await duration(), 0.1, "an empty Duration is refused");
  assert.equal(await num(p, "#duration"), 0.1, "the field shows the value in force");
  assert.match((await status(p)).text, /Duration/, "#status says the empty Duration was refused");

  // Key Scale in [0.1, 10].
  const k = (await scene(p)).keys[0];
  await clickWorld(p, k.x, k.y); // select key 1
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), 0);
  const scale = async () => (await scene(p)).keys[0].scale;
  for (const [typed, want] of [["0", 0.1], ["-3", 0.1], ["50", 10], ["2", 2]]) {
    await clearStatus(p);
    await enter(p, "#key-scale", typed);
    const got = await scale();
    assert.equal(got, want, `Scale ${typed}: the key's scale must be ${want} (it is ${got})`);
    assert.equal(await num(p, "#key-scale"), want, `Scale ${typed}: the field shows the value in force (it shows ${await p.inputValue("#key-scale")})`);
    if (typed !== "2") assert.match((await status(p)).text, /Scale/i, `Scale ${typed}: #status says it was clamped`);
  }
  await clearStatus(p);
  await enter(p, "#key-scale", "");
  assert.equal(await scale(), 2, "an empty Scale is refused");
  assert.equal(await num(p, "#key-scale"), 2, "the Scale field shows the value in force");
  assert.match((await status(p)).text, /Scale/i);
  // Angle: any finite number of degrees.
  await enter(p, "#key-angle", "720");
  assert.ok(Math.abs((await scene(p)).keys[0].angle - 4 * Math.PI) < 1e-9, "Angle 720° is taken");
  await shot(p, "defect-11-fields", "#key-fields");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 12

test("defect 12: switching kinds keeps the curve exactly (toBezier before = after)", async () => {
  const p = await fresh();
  await p.click("#tour-start");
  await p.click("#tour-next"); // step 2: a Hermite segment
  assert.equal((await scene(p)).kind, "hermite");
  const h0 = await bezierOf(p);
  await p.selectOption("#kind", "bezier");
  const b0 = await bezierOf(p);
  await shot(p, "defect-12-hermite-to-bezier");
  const d0 = relDiff(h0, b0);
  assert.ok(d0 < 1e-9, `Hermite → Bézier of tour step 2 must be the same cubic (handles at P ± T/3): toBezier differs by ${d0.toExponential(2)} of its size`);

  // Hermite → Bézier → Hermite gives back an edited tangent.
  await p.keyboard.press(`${MOD}+z`);
  let s = await scene(p);
  assert.equal(s.kind, "hermite");
  const i = s.tangents.findIndex((t, j) => {
    const x = s.keys[j].x + t[0] / 3, y = s.keys[j].y + t[1] / 3;
    return x > 20 && x < BOARD.width - 20 && y > 20 && y < BOARD.height - 20;
  });
  assert.ok(i >= 0, "a tangent handle on the board");
  const handle = [s.keys[i].x + s.tangents[i][0] / 3, s.keys[i].y + s.tangents[i][1] / 3];
  await dragWorld(p, handle, [40, 30]);
  s = await scene(p);
  const edited = s.tangents.flat();
  assert.ok(Math.abs(s.tangents[i][0] - 3 * (handle[0] - s.keys[i].x)) > 20, "the tangent was edited by its handle");
  await p.selectOption("#kind", "bezier");
  await p.selectOption("#kind", "hermite");
  const back = (await scene(p)).tangents.flat();
  const d1 = relDiff(edited, back);
  assert.ok(d1 < 1e-9, `Hermite → Bézier → Hermite must give back the edited tangents: they differ by ${d1.toExponential(2)} (${JSON.stringify(edited)} → ${JSON.stringify(back)})`);

  // Centripetal Catmull-Rom (the default scene) → Bézier.
  await p.click("#reset");
  s = await scene(p);
  assert.equal(s.kind, "catmull-rom");
  assert.equal(s.alpha, 0.5);
  const c0 = await bezierOf(p);
  await p.selectOption("#kind", "bezier");
  const c1 = await bezierOf(p);
  const d2 = relDiff(c0, c1);
  assert.ok(d2 < 1e-9, `centripetal Catmull-Rom → Bézier must keep the shape: toBezier differs by ${d2.toExponential(2)}`);

  // A B-spline → Bézier and → Hermite: its keys move to its joints, the curve stays (a
  // B-spline is C2, so Hermite's tangents are exact too).
  for (const to of ["bezier", "hermite"]) {
    await p.click("#reset");
    await p.selectOption("#kind", "bspline");
    const b = await bezierOf(p);
    await p.selectOption("#kind", to);
    const d3 = relDiff(b, await bezierOf(p));
    assert.ok(d3 < 1e-9, `B-spline → ${to} must keep the curve: toBezier differs by ${d3.toExponential(2)}`);
  }
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 13

test("defect 13: the tangent arrow is drawn at a visible length, not under the object", async () => {
  const p = await fresh({ init: recorder });
  await scrubTo(p, 0.2);
  await p.check("[data-overlay=frenet]");
  await frames(p, 3);
  const r = await p.evaluate(() => {
    const { store, view, object } = window.inbetween;
    const u = store.animation.uAt(store.time);
    const t = store.curve.derivativeAt(u, 1);
    const [ox, oy] = view.toScreen(object.x, object.y).map((v) => v * view.dpr);
    return { strokes: window.__rec.stage.strokes, o: [ox, oy], t: [t[0], t[1]], dpr: view.dpr, errors: window.inbetween.drawErrors };
  });
  const tn = Math.hypot(...r.t);
  const dir = [r.t[0] / tn, r.t[1] / tn];
  // Every stroked line segment along the tangent that passes through the object: how far it
  // reaches from the object's centre.
  let reach = 0;
  for (const s of r.strokes) {
    for (let k = 1; k < s.path.length; k++) {
      const a = s.path[k - 1], b = s.path[k];
      if (b.op !== "L" || !a.p) continue;
      const v = [b.p[0] - a.p[0], b.p[1] - a.p[1]];
      const len = Math.hypot(...v);
      if (len < 1) continue;
      const cos = (v[0] * dir[0] + v[1] * dir[1]) / len;
      if (Math.abs(cos) < Math.cos((10 * Math.PI) / 180)) continue;
      // Distance from the object's centre to the segment.
      const t = Math.max(0, Math.min(1, ((r.o[0] - a.p[0]) * v[0] + (r.o[1] - a.p[1]) * v[1]) / (len * len)));
      const gap = Math.hypot(a.p[0] + t * v[0] - r.o[0], a.p[1] + t * v[1] - r.o[1]);
      if (gap > 3 * r.dpr) continue;
      reach = Math.max(reach, ...[a.p, b.p].map((q) => Math.hypot(q[0] - r.o[0], q[1] - r.o[1])));
    }
  }
  reach /= r.dpr;
  await shot(p, "defect-13-tangent");
  assert.ok(reach >= 40, `the tangent arrow must reach at least 40 px from the object (tens of pixels); it reaches ${reach.toFixed(1)} px (drawErrors ${JSON.stringify(r.errors)})`);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 14

test("defect 14: the onion skin's key frames are at the keys (constant speed), in-betweens scaled by the channel", async () => {
  const p = await fresh({ init: recorder });
  await p.selectOption("#speed", "constant");
  await scrubTo(p, 0.2);
  await p.check("[data-overlay=onion]");
  await frames(p, 3);
  const r = await p.evaluate(() => {
    const { store, view, object, overlays } = window.inbetween;
    const S = (x, y) => view.toScreen(x, y).map((v) => v * view.dpr);
    const a = store.animation;
    const fps = overlays.show.fps;
    const st = a.inbetweens(fps);
    const between = [];
    for (let k = 0; 3 * k < st.length; k++) between.push({ p: S(st[3 * k], st[3 * k + 1]), scale: a.channelsAt(k / fps).scale });
    return {
      fills: window.__rec.stage.fills.map((f) => ({ sig: JSON.stringify(f.path.map((q) => q.raw ?? q.op)), c: [f.m[4], f.m[5]], size: Math.hypot(f.m[0], f.m[1]), alpha: f.alpha })),
      o: S(object.x, object.y),
      keys: store.scene.keys.map((k) => S(k.x, k.y)),
      between,
      dpr: view.dpr,
      errors: window.inbetween.drawErrors,
    };
  });
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
  // The glyph of the object: the last fill at the object's place; its copies are the frames.
  const liveAt = r.fills.findLastIndex((f) => dist(f.c, r.o) < 1);
  assert.ok(liveAt >= 0, "the object is drawn");
  const glyphs = r.fills.filter((f, i) => i !== liveAt && f.sig === r.fills[liveAt].sig);
  const strong = glyphs.filter((g) => g.alpha >= 0.6);
  const weak = glyphs.filter((g) => g.alpha < 0.6);
  assert.ok(strong.length >= r.keys.length - 1,
    `the key frames are drawn stronger (${strong.length} strong frames; drawErrors ${JSON.stringify(r.errors)})`);
  await shot(p, "defect-14-onion");
  const tol = 1.5 * r.dpr;
  const off = strong.map((g) => Math.min(...r.keys.map((k) => dist(g.c, k))));
  assert.ok(off.every((o) => o < tol),
    `at constant speed every strong frame must be at a key; they are ${off.map((o) => o.toFixed(1)).join(", ")} px from the nearest key`);
  for (const [i, k] of r.keys.entries()) {
    assert.ok(strong.some((g) => dist(g.c, k) < tol), `key ${i + 1} has a strong frame`);
  }
  // Each in-between with its own scale: drawn size / channel scale is the same for all.
  assert.ok(weak.length >= 0.8 * r.between.length, `the in-betweens are drawn (${weak.length} of ${r.between.length})`);
  const ratios = [];
  for (const g of weak) {
    const b = r.between.reduce((best, q) => (dist(q.p, g.c) < dist(best.p, g.c) ? q : best));
    if (dist(b.p, g.c) < tol) ratios.push(g.size / b.scale);
  }
  assert.ok(ratios.length >= 0.8 * weak.length, "the in-betweens are at the inbetweens() states");
  const spread = Math.max(...ratios) / Math.min(...ratios) - 1;
  assert.ok(spread < 0.02, `each in-between must be drawn at its own scale from the scale channel: size/scale varies by ${(100 * spread).toFixed(0)} %`);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 15

test("defect 15: subdivision drawn over the curve with a depth legend; the distance plot is not clipped", async () => {
  const p = await fresh({ init: recorder });
  await scrubTo(p, 0.2);
  /** Of the curve's samples away from keys, knobs and the object: the fraction drawn in the curve's colour. */
  const curveColoured = () => p.evaluate(() => {
    const { store, view, object } = window.inbetween;
    const hex = getComputedStyle(document.documentElement).getPropertyValue("--curve").trim();
    const m = hex.match(/^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i);
    if (!m) return { error: `--curve is ${hex}` };
    const rgb = m.slice(1).map((h) => parseInt(h, 16));
    const S = (x, y) => view.toScreen(x, y);
    const avoid = [...store.scene.keys.flatMap((k) => [S(k.x, k.y), S(k.x + 26 * Math.cos(k.angle) / view.scale, k.y + 26 * Math.sin(k.angle) / view.scale)]), S(object.x, object.y)];
    const v = store.curve.sample(400);
    let n = 0, blue = 0;
    for (let i = 0; i < v.length; i += 2) {
      const [x, y] = S(v[i], v[i + 1]);
      if (avoid.some(([ax, ay]) => Math.hypot(ax - x, ay - y) < 30)) continue;
      const d = view.ctx.getImageData(Math.floor(x * view.dpr), Math.floor(y * view.dpr), 1, 1).data;
      n++;
      if (d[3] > 250 && Math.abs(d[0] - rgb[0]) <= 10 && Math.abs(d[1] - rgb[1]) <= 10 && Math.abs(d[2] - rgb[2]) <= 10) blue++;
    }
    return { n, fraction: blue / n };
  });
  const depthWords = () => p.evaluate(() => (document.body.innerText.match(/depth/gi) ?? []).length);
  const off = await curveColoured();
  assert.ok(!off.error, off.error);
  assert.ok(off.n > 100 && off.fraction > 0.8, `(control: without the overlay the curve's samples are the curve's colour: ${off.fraction})`);
  const wordsOff = await depthWords();
  await p.check("[data-overlay=subdivision]");
  await frames(p, 3);
  const on = await curveColoured();
  await shot(p, "defect-15-subdivision");
  assert.ok(on.fraction < 0.5,
    `the subdivision pieces must be drawn over the curve: ${(100 * on.fraction).toFixed(0)} % of the curve's pixels still show the curve's colour`);
  const texts = await p.evaluate(() => window.__rec.stage.texts.map((t) => t.text));
  assert.ok(texts.some((t) => /depth/i.test(t)) || (await depthWords()) > wordsOff,
    `a legend for the depth colours is shown (stage texts: ${JSON.stringify(texts)})`);
  await p.uncheck("[data-overlay=subdivision]");

  // Elastic-out overshoots: the distance plot widens its range rather than clipping.
  await p.selectOption("#ease", JSON.stringify("elastic-out"));
  await frames(p, 3);
  const r = await p.evaluate(() => {
    const { store } = window.inbetween;
    const a = store.animation;
    let top = 0;
    for (let i = 0; i <= 200; i++) top = Math.max(top, a.distanceAt((a.duration * i) / 200 * (1 - 1e-12)));
    const c = document.getElementById("plot-motion");
    return { over: top / a.pathLength, strokes: window.__rec["plot-motion"]?.strokes ?? [], w: c.width, h: c.height };
  });
  assert.ok(r.over > 1.05, `(elastic-out overshoots the path's length: ${r.over})`);
  const pts = r.strokes.flatMap((s) => s.path.filter((q) => q.p).map((q) => q.p));
  assert.ok(pts.length > 200, "the distance and speed curves are drawn");
  const outside = pts.filter(([x, y]) => x < -0.5 || y < -0.5 || x > r.w + 0.5 || y > r.h + 0.5);
  await shot(p, "defect-15-distance-plot", "#plot-motion");
  assert.equal(outside.length, 0,
    `the distance plot must widen its range for elastic-out: ${outside.length} points lie outside its ${r.w}×${r.h} canvas (e.g. y = ${outside[0]?.[1].toFixed(1)})`);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 16

test("defect 16: the player shows its errors inside the element, readably", async () => {
  // A bad controls attribute stays reported after the scene loads.
  const html = `<!doctype html><meta charset="utf-8"><title>defect 16</title>
<script type="module" src="js/player.js"></script>
<inbetween-player id="z" scene="scenes/loop.json" controls="play,zoom"></inbetween-player>`;
  const p = await playerPage("defect-16.html", {
    routes: [[(u) => u.pathname === "/defect-16.html", (route) => route.fulfill({ contentType: "text/html", body: html })]],
  });
  await p.waitForFunction(() => document.getElementById("z")?.scene && document.getElementById("z").state);
  await p.waitForTimeout(200);
  const e1 = await playerError(p, "z");
  await shot(p, "defect-16-controls");
  assert.ok(e1.visible, `controls="play,zoom": the error must stay shown once the scene loads (${JSON.stringify(e1)})`);
  assert.match(e1.text, /controls: unknown zoom/);
  await p.context().close();

  // The wasm cannot load.
  const q = await playerPage("players.html", {
    routes: [["**/*.wasm", (route) => route.fulfill({ status: 404, contentType: "text/plain", body: "not found" })]],
  });
  const shownQ = await waitPlayerError(q, "a");
  const e2 = await playerError(q, "a");
  await shot(q, "defect-16-no-wasm");
  assert.ok(shownQ && e2.visible, `without its wasm the player must say so inside the element, not stay blank (${JSON.stringify(e2)})`);
  assert.match(e2.text, /^inbetween could not start: /);
  await q.context().close();

  // The package's JS glue cannot load (no pkg/ next to the page), in a player page and in
  // the embed: the element still says why, inside itself.
  for (const [page, id] of [["players.html", "a"], ["embed.html", "player"]]) {
    const g = await playerPage(page, {
      routes: [["**/pkg/**", (route) => route.fulfill({ status: 404, contentType: "text/plain", body: "not found" })]],
    });
    const shown = await waitPlayerError(g, id);
    const e = await playerError(g, id);
    assert.ok(shown && e.visible, `${page} without pkg/: the player must say so, not stay blank (${JSON.stringify(e)})`);
    assert.match(e.text, /^inbetween could not start: /);
    await g.context().close();
  }

  // A host page whose CSP forbids compiling wasm (no 'wasm-unsafe-eval').
  const strict = `<!doctype html><meta charset="utf-8"><title>strict</title>
<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self'">
<script type="module" src="js/player.js"></script>
<inbetween-player id="s" scene="scenes/loop.json"></inbetween-player>`;
  const c = await playerPage("strict.html", {
    routes: [[(u) => u.pathname === "/strict.html", (route) => route.fulfill({ contentType: "text/html", body: strict })]],
  });
  const shownC = await waitPlayerError(c, "s");
  const e4 = await playerError(c, "s");
  await shot(c, "defect-16-strict-csp");
  assert.ok(shownC && e4.visible, `under a CSP without 'wasm-unsafe-eval' the player says so (${JSON.stringify(e4)})`);
  assert.match(e4.text, /^inbetween could not start: /);
  await c.context().close();

  // A broken embed hash.
  const r = await playerPage("embed.html#scene=garbage");
  const shownR = await waitPlayerError(r, "player");
  const e3 = await playerError(r, "player");
  await shot(r, "defect-16-embed-hash");
  assert.ok(shownR && e3.visible, `a broken embed hash is reported inside the player (${JSON.stringify(e3)})`);
  assert.match(e3.text, /^The link's scene could not be read/, `a broken embed hash reads "The link's scene could not be read …" (it reads ${JSON.stringify(e3.text)})`);
  assert.doesNotMatch(e3.text, /\uFFFD/, "no mojibake in the message");
  await r.context().close();
});

// 17

test("defect 17: the player's scene attribute: the last assignment wins over a slower earlier one", async () => {
  const SLOW = doc({ path: { kind: "natural", points: [[100, 500], [480, 100], [860, 500]] }, duration: 2, loop: "repeat" });
  const FAST = doc({ path: { kind: "linear", points: [[100, 100], [860, 500]] }, duration: 2, loop: "repeat" });
  let slowServed = false;
  const p = await playerPage("players.html", {
    routes: [
      [(u) => u.pathname.endsWith("/scenes/defect-slow.json"), async (route) => {
        await new Promise((r) => setTimeout(r, 1500));
        await route.fulfill({ contentType: "application/json", body: JSON.stringify(SLOW) });
        slowServed = true;
      }],
      [(u) => u.pathname.endsWith("/scenes/defect-fast.json"), (route) => route.fulfill({ contentType: "application/json", body: JSON.stringify(FAST) })],
    ],
  });
  await p.waitForFunction(() => document.getElementById("a").state);
  await p.evaluate(() => {
    const a = document.getElementById("a");
    a.setAttribute("scene", "scenes/defect-slow.json");
    a.setAttribute("scene", "scenes/defect-fast.json");
  });
  await p.waitForFunction(() => document.getElementById("a").scene?.kind === "linear");
  const t0 = Date.now();
  while (!slowServed && Date.now() - t0 < 5000) await p.waitForTimeout(50);
  assert.ok(slowServed, "(the slow scene was served)");
  await p.waitForTimeout(500);
  const kind = await p.evaluate(() => document.getElementById("a").scene.kind);
  await shot(p, "defect-17-last-wins");
  assert.equal(kind, "linear", `the last scene assigned (fast, linear) must stay after the slow one arrives; the player shows the stale ${kind} scene`);
  assert.equal(await p.evaluate(() => document.getElementById("a").scene.keys.length), 2);
  assert.equal((await playerError(p, "a")).visible, false);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 18

test("defect 18: every tour step's text agrees with its scene, and its handles are on the board", async () => {
  const p = await fresh();
  await p.click("#tour-start");
  const steps = [];
  for (let i = 0; i < 40; i++) {
    steps.push(await p.evaluate(() => {
      const { store } = window.inbetween;
      const s = store.scene;
      const handles = [];
      for (const [h1, h2] of s.handles ?? []) handles.push(h1, h2);
      (s.tangents ?? []).forEach((t, j) => handles.push([s.keys[j].x + t[0] / 3, s.keys[j].y + t[1] / 3]));
      const ends = [s.keys[0], s.keys.at(-1)].map((k) => store.curve.nearest([k.x, k.y]).distance);
      return {
        title: document.getElementById("tour-title").textContent,
        text: document.getElementById("tour-text").textContent,
        kind: s.kind,
        clamped: s.clamped,
        handles,
        ends,
        classes: store.curve.continuity().map((j) => j.class),
        last: document.getElementById("tour-next").disabled,
      };
    }));
    if (i === 1) await shot(p, "defect-18-tour-step-2");
    if (steps.at(-1).last) break;
    await p.focus("#tour-next");
    await p.keyboard.press("Enter"); // Next
  }
  assert.ok(steps.length >= 10, `${steps.length} tour steps`);
  const problems = [];
  const onBoard = ([x, y]) => x >= 0 && x <= BOARD.width && y >= 0 && y <= BOARD.height;
  steps.forEach((s, i) => {
    const name = `step ${i + 1} (${s.title})`;
    for (const h of s.handles) if (!onBoard(h)) problems.push(`${name}: a handle at (${h.join(", ")}) is outside the 960×600 board`);
    if (/only C1/i.test(s.text) && s.classes.includes("C2")) problems.push(`${name}: the text says "only C1" but its joints are ${s.classes.join(" ")}`);
    for (const sentence of s.text.split(/(?<=[.;:])\s+/)) {
      if (/(does not|doesn't|do not) pass through/i.test(sentence) && !/\b(end|ends|inner|interior|middle)\b/i.test(sentence)) {
        if (s.ends.some((d) => d < 1)) problems.push(`${name}: the text says "${sentence.trim()}" but the curve (${s.kind}${s.kind === "bspline" && s.clamped ? ", clamped" : ""}) passes through its end points`);
      }
    }
  });
  const g1 = steps.findIndex((s) => s.classes.includes("G1"));
  const explained = steps.some((s) => /\bG1\b/.test(s.text) && /(direction|geometric|parallel|magnitude|length)/i.test(s.text));
  if (g1 >= 0 && !explained) problems.push(`step ${g1 + 1} (${steps[g1].title}) shows G1 joints, and no step's text explains G1`);
  await shot(p, "defect-18-tour-last");
  assert.deepEqual(problems, [], `the tour contradicts its scenes:\n  ${problems.join("\n  ")}`);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// 19

test("defect 19: keyboard: the canvas and the timeline are one tab stop each; keys are added and edited by keyboard", async () => {
  const p = await fresh();
  const active = () => p.evaluate(() => {
    const e = document.activeElement;
    if (!e || e === document.body) return "body";
    if (e.classList.contains("mark")) return ".mark";
    return e.id ? `#${e.id}` : `${e.tagName.toLowerCase()}[${[...document.querySelectorAll("*")].indexOf(e)}]`;
  });
  const selected = () => p.evaluate(() => window.inbetween.store.selected);
  /** Start sequential focus navigation from the top: a click on the (unfocusable) heading. */
  const fromTop = async () => {
    await top(p);
    await p.evaluate(() => document.activeElement?.blur());
    await p.click("header h1");
  };
  await fromTop();
  let i = 0;
  while ((await active()) !== "#stage" && i++ < 10) await p.keyboard.press("Tab");
  assert.equal(await active(), "#stage", "Tab from the top reaches the canvas");
  await p.keyboard.press("]");
  assert.equal(await selected(), 0, `] on the canvas must select the first key (the selection is ${await selected()})`);
  await p.keyboard.press("Tab");
  assert.notEqual(await active(), "#stage", "Tab leaves the canvas");
  assert.equal(await selected(), 0, "the selection stays when focus leaves the canvas");
  i = 0;
  while ((await active()) !== "#key-angle" && i++ < 80) await p.keyboard.press("Tab");
  assert.equal(await active(), "#key-angle", "Tab reaches the selected key's Angle field");
  await p.keyboard.press(`${MOD}+a`);
  await p.keyboard.type("45");
  await p.keyboard.press("Tab");
  assert.ok(Math.abs((await scene(p)).keys[0].angle - Math.PI / 4) < 1e-9, "typing 45 in Angle turns key 1 by 45°");
  assert.equal(await active(), "#key-scale");
  await p.keyboard.press(`${MOD}+a`);
  await p.keyboard.type("2");
  await p.keyboard.press("Tab");
  assert.equal((await scene(p)).keys[0].scale, 2, "typing 2 in Scale scales key 1");

  // Enter adds a key: with none selected, at the middle of the board.
  await p.focus("#stage");
  await p.keyboard.press("Escape");
  assert.equal(await selected(), -1, "Escape deselects");
  const n0 = (await scene(p)).keys.length;
  await p.keyboard.press("Enter");
  let s = await scene(p);
  assert.equal(s.keys.length, n0 + 1, "Enter on the canvas adds a key");
  assert.ok(s.keys.some((k) => Math.abs(k.x - 480) < 1 && Math.abs(k.y - 300) < 1), "with none selected, at the middle of the board");
  // With a key selected: after it, on the curve.
  await p.keyboard.press("Escape");
  await p.keyboard.press("]");
  const j = await selected();
  assert.ok(j >= 0);
  const old = await p.evaluate(() => [...window.inbetween.store.curve.sample(4000)]);
  const before = (await scene(p)).keys;
  await p.keyboard.press("Enter");
  s = await scene(p);
  assert.equal(s.keys.length, before.length + 1, "Enter with a key selected adds a key");
  const added = s.keys[j + 1];
  let near = Infinity;
  for (let k = 0; k + 3 < old.length; k += 2) {
    const [ax, ay, bx, by] = old.slice(k, k + 4);
    const l2 = (bx - ax) ** 2 + (by - ay) ** 2 || 1;
    const t = Math.max(0, Math.min(1, ((added.x - ax) * (bx - ax) + (added.y - ay) * (by - ay)) / l2));
    near = Math.min(near, Math.hypot(added.x - ax - t * (bx - ax), added.y - ay - t * (by - ay)));
  }
  assert.ok(near < 1, `the key added after the selected one lies on the curve (${near.toFixed(2)} away)`);
  assert.deepEqual([s.keys[j], s.keys[j + 2]], [before[j], before[(j + 1) % before.length]], "between the selected key and the next");

  // 200 keys: still one tab stop for the canvas and one for the timeline.
  await p.evaluate(() => {
    const { store } = window.inbetween;
    const keys = Array.from({ length: 200 }, (_, i) => ({ x: 60 + (840 * i) / 199, y: 300 + 180 * Math.sin(i * 0.3), angle: 0, scale: 1 }));
    store.commit({ ...store.scene, kind: "catmull-rom", closed: false, keys, keyTimes: null, tangents: null, handles: null });
  });
  await fromTop();
  const seq = [];
  for (let k = 0; k < 300; k++) {
    await p.keyboard.press("Tab");
    const a = await active();
    if (a === "body" || (seq.length && a === seq[0])) break;
    seq.push(a);
  }
  await shot(p, "defect-19-keyboard");
  let run = 0, longest = 0;
  for (const a of seq) longest = Math.max(longest, (run = a === "#stage" ? run + 1 : 0));
  assert.equal(longest, 1, `the canvas must be one tab stop: Tab kept focus on it for ${longest} presses (one per key)`);
  const marks = seq.filter((a) => a === ".mark").length;
  assert.equal(marks, 0, `the timeline must be one tab stop: Tab visited ${marks} key-time marks`);
  assert.equal(seq.filter((a) => a === "#track").length, 1, "the track is a tab stop");
  assert.ok(seq.length < 100, `${seq.length} tab stops in all with 200 keys`);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// Found by trying the fixed page as a new user would.

test("review: a scene with coordinates at 1e8 (well inside ±1e100) draws at an interactive rate", async () => {
  const p = await fresh();
  const far = doc({ path: { kind: "catmull-rom", points: [[1e8, 300], [480, -1e8], [800, 400], [300, 500]] }, duration: 3, loop: "repeat" });
  const t0 = Date.now();
  await p.goto(env.url + link(far));
  await ready(p);
  // Two real frames, by the wall clock (the page's own frameMs does not see the canvas's work).
  const ms = await p.evaluate(() => new Promise((done) => {
    const t = performance.now();
    requestAnimationFrame(() => requestAnimationFrame(() => done(performance.now() - t)));
  }));
  await shot(p, "review-far-coordinates");
  assert.ok(Date.now() - t0 < 10000, `the page took ${Date.now() - t0} ms to open`);
  assert.ok(ms < 500, `two frames took ${ms.toFixed(0)} ms`);
  assert.equal((await scene(p)).keys[0].x, 1e8);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

test("review: a key dragged past the canvas's edge stops at the board's edge", async () => {
  const p = await fresh();
  const k = (await scene(p)).keys[3];
  const [kx, ky] = await screen(p, k.x, k.y);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.mouse.move(2000, -50, { steps: 8 });
  await p.mouse.up();
  const moved = (await scene(p)).keys[3];
  assert.deepEqual([moved.x, moved.y], [BOARD.width, 0], `the key was dropped at ${moved.x}, ${moved.y}`);
  await p.context().close();
});

test("review: on the timeline the playhead follows the key it retimes, and End shows the end", async () => {
  const p = await fresh();
  await p.click("#play"); // pause
  await p.focus("#track");
  await p.keyboard.press("Home"); // from the start, however long the page played
  await p.keyboard.press("]");
  await p.keyboard.press("]");
  for (let i = 0; i < 3; i++) await p.keyboard.press("Shift+ArrowLeft");
  const { time, kt } = await p.evaluate(() => ({ time: window.inbetween.store.time, kt: [...window.inbetween.store.animation.keyTimes] }));
  assert.ok(Math.abs(time - kt[2]) < 1e-9, `the playhead is at ${time}, the retimed key at ${kt[2]}`);
  await p.keyboard.press("End");
  await frames(p, 2);
  assert.match(await text(p, "#readout"), /^6\.00 \/ 6\.00 s$/);
  await p.context().close();
});

// Found by the second review (fresh eyes on the fixed page).

test("review 2, defect 1: Recover, then Undo, then reload: the recovered scene is offered again, never lost", async () => {
  const p = await fresh();
  await addAt(p, 900, 560);
  const mine = await scene(p); // the person's work: 8 keys, autosaved
  const mineText = await stored(p);
  await p.close();

  // A link displaces it (kept for Recover); a reload forgets the history.
  const q = await tab(p, link(NATURAL));
  await reload(q);
  assert.equal((await scene(q)).kind, "natural");
  assert.equal(await shown(q, "#recover"), true, "#recover offers the scene from before the link");
  await q.click("#recover");
  assert.deepEqual(await scene(q), mine, "Recover brings the work back");
  assert.equal(await recovery(q), null, "the slot is emptied once the recovered scene is saved (and on screen)");
  assert.deepEqual(JSON.parse(await stored(q)), JSON.parse(mineText), "the recovered scene is autosaved");

  // Undo of the Recover: the recovered text goes back in the slot, and Recover is offered again.
  await q.click("#undo");
  assert.equal((await scene(q)).kind, "natural", "Undo goes back to the scene before the Recover");
  const back = await recovery(q);
  assert.ok(back, "after undoing a Recover, inbetween.recovery must hold the recovered scene again (it is empty: a reload would lose it)");
  assert.deepEqual(JSON.parse(back.text), JSON.parse(mineText), "the slot holds the recovered text");
  assert.equal(back.reason, "link", "with the reason it had");
  assert.equal(await shown(q, "#recover"), true, "#recover is shown again");
  // Redo of it empties the slot again (the scene is on screen and saved).
  await q.click("#redo");
  assert.deepEqual(await scene(q), mine);
  assert.equal(await recovery(q), null, "Redo of the Recover empties the slot again");
  assert.equal(await shown(q, "#recover"), false);
  // Undo, then an edit (the Recover is no longer redoable), then reload: still offered.
  await q.keyboard.press(`${MOD}+z`);
  await addAt(q, 900, 560);
  assert.equal((await scene(q)).keys.length, 4);
  await reload(q);
  assert.equal((await scene(q)).keys.length, 4, "the reload shows the last edit");
  assert.equal(await shown(q, "#recover"), true, "after the reload #recover still offers the recovered scene");
  await shot(q, "review2-recover-undo-reload", "#recover");
  await q.click("#recover");
  assert.deepEqual(await scene(q), mine, "and it comes back");
  assert.deepEqual(q.uncaught, []);
  await q.context().close();
});

test("review 2, defect 2: an informational status is cleared by the next edit; Saved again. and errors that hold are kept", async () => {
  const init = () => {
    const orig = Storage.prototype.setItem;
    Storage.prototype.setItem = function (k, v) {
      if (window.__full && String(k).startsWith("inbetween.")) throw new DOMException("quota", "QuotaExceededError");
      return orig.call(this, k, v);
    };
  };
  const p = await fresh({ init });
  const nudge = async () => {
    await p.evaluate(() => {
      window.inbetween.store.selected = 0;
      document.getElementById("stage").focus();
    });
    await p.keyboard.press("ArrowDown");
  };
  await nudge();
  // Another tab saves: this tab says so; its next edit keeps the other's scene for Recover.
  const q = await tab(p);
  await q.evaluate(() => {
    window.inbetween.store.selected = 1;
    document.getElementById("stage").focus();
  });
  await q.keyboard.press("ArrowUp");
  await p.waitForFunction(() => /Another tab saved/.test(document.getElementById("status").textContent));
  await q.close();
  await nudge();
  const after = await status(p);
  await shot(p, "review2-status-after-edit");
  assert.doesNotMatch(after.text, /Another tab saved|at your next edit/, `after the edit, #status still says ${JSON.stringify(after.text)}`);
  assert.equal(await shown(p, "#recover"), true, "the other tab's scene is offered by #recover");

  // A link's message goes at the next edit.
  await p.goto(env.url + link(NATURAL));
  await ready(p);
  assert.match((await status(p)).text, /^Opened the scene from the link/);
  await nudge();
  assert.equal((await status(p)).text, "", "the link's message is gone after an edit");

  // An import's message too; and Undo counts as an edit.
  await p.setInputFiles("#import", file("review2-import.json", NATURAL));
  await p.waitForFunction(() => /^Imported/.test(document.getElementById("status").textContent));
  await p.click("#undo");
  assert.equal((await status(p)).text, "", "the import's message is gone after Undo");

  // Not saved holds over edits; the edit that saves again says "Saved again.", the next clears it.
  await p.evaluate(() => (window.__full = true));
  await nudge();
  assert.match((await status(p)).text, /^Not saved:/);
  await nudge();
  const still = await status(p);
  assert.match(still.text, /^Not saved:/, "Not saved stays while it holds");
  assert.ok(still.error);
  await p.evaluate(() => (window.__full = false));
  await nudge();
  assert.match((await status(p)).text, /^Saved again\.$/, "the edit that saves again says so");
  await nudge();
  assert.equal((await status(p)).text, "", "and the edit after it clears it");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

test("review 2, defect 3: an imported or linked duration outside the Duration field's 0.1–3600 s is clamped, and said", async () => {
  const p = await fresh();
  const natural = (duration, keyTimes) => doc({ path: { kind: "natural", points: [[100, 100], [300, 400], [600, 150]] }, duration, ...(keyTimes ? { keyTimes } : {}), loop: "repeat" });
  const cases = [
    [1e8, 3600, "file"],
    [1e-5, 0.1, "file"],
    [5e5, 3600, "link"],
    [1e-6, 0.1, "link"],
  ];
  for (const [given, want, how] of cases) {
    await clearStatus(p);
    if (how === "file") {
      await p.setInputFiles("#import", file(`review2-duration-${given}.json`, natural(given, [0, given / 4, given])));
      await p.waitForFunction(() => document.getElementById("status").textContent !== "");
    } else {
      await p.goto(env.url + link(natural(given)));
      await ready(p);
    }
    const s = await scene(p);
    assert.equal(s.duration, want, `${how} with duration ${given}: the scene's duration must be ${want}, is ${s.duration}`);
    assert.equal(await num(p, "#duration"), want, `${how} with duration ${given}: the Duration field shows the value in force`);
    if (s.keyTimes) assert.deepEqual(s.keyTimes, [0, want / 4, want], "the key times are scaled with the duration");
    const st = await status(p);
    assert.match(st.text, /duration/i, `${how} ${given}: #status names the field (${JSON.stringify(st.text)})`);
    assert.match(st.text, /0\.1–3600 s/, `${how} ${given}: #status states the rule`);
    assert.match(st.text, new RegExp(`set to ${want} s`), `${how} ${given}: #status says what it was set to`);
    assert.equal(JSON.parse(await stored(p)).animation.duration, want, "the saved scene holds the clamped duration");
  }
  await shot(p, "review2-duration-clamped", "#duration");
  // A key's scale and angle are held to their fields' ranges the same way.
  const keyed = doc({ path: { kind: "natural", points: [[100, 100], [300, 400], [600, 150]] }, duration: 3, channels: { scale: [50, 1, 0.01] }, rotations: [0, 1000, 0] });
  await p.setInputFiles("#import", file("review2-scale.json", keyed));
  await p.waitForFunction(() => /^Imported review2-scale/.test(document.getElementById("status").textContent));
  const k = (await scene(p)).keys;
  assert.deepEqual(k.map((key) => key.scale), [10, 1, 0.1], "scales outside 0.1–10 are set to the nearer end");
  assert.ok(Math.abs(k[1].angle - 200 * Math.PI) < 1e-9, `an angle of 1000 rad (57296°) is set to 36000° (it is ${k[1].angle} rad)`);
  const st = (await status(p)).text;
  assert.match(st, /Scale: 2 keys outside the Scale field's 0\.1–10; set to the nearer end/, st);
  assert.match(st, /Angle: 1 key outside the Angle field's ±36000°/, st);
  // In range: kept as given, and no note.
  await p.goto(env.url + link(natural(3600)));
  await ready(p);
  assert.equal((await scene(p)).duration, 3600);
  assert.doesNotMatch((await status(p)).text, /outside/);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

test("review 2: the Link field is emptied by the next change (it would share the scene as it was); on a phone Recover's ✕ stays beside it", async () => {
  const p = await fresh({ width: 390, height: 844 });
  await p.click("#share");
  assert.match(await p.inputValue("#share-url"), /#scene=/);
  await p.evaluate(() => {
    window.inbetween.store.selected = 0;
    document.getElementById("stage").focus();
  });
  await p.keyboard.press("ArrowDown");
  assert.equal(await p.inputValue("#share-url"), "", "after an edit the Link field no longer offers the old scene's link");
  await p.click("#share");
  const url = await p.inputValue("#share-url");
  assert.equal(JSON.parse(Buffer.from(url.split("#scene=")[1], "base64url").toString("utf8")).animation.path.points[0][1],
    (await scene(p)).keys[0].y, "Share link again offers the scene on screen");
  await p.click("#undo");
  assert.equal(await p.inputValue("#share-url"), "", "Undo empties it too");

  // The longest Recover label, at 390 px: the ✕ on the same line.
  await p.goto(env.url + link(NATURAL));
  await ready(p);
  const [a, b] = await p.evaluate(() => ["recover", "recover-dismiss"].map((id) => document.getElementById(id).getBoundingClientRect()));
  await shot(p, "review2-phone-recover", "#recover");
  assert.ok(Math.abs(a.top - b.top) < 2 && b.left > a.right, `#recover-dismiss is at (${b.left}, ${b.top}), #recover at (${a.left}, ${a.top})–${a.right}`);
  assert.ok(b.right <= 390, "and on the screen");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

// ---------------------------------------------------------------------------------------
// Found by the third review (fresh eyes on the page again).

/**
 * An init script: while localStorage holds "test.noRecovery", writing inbetween.recovery
 * throws as a nearly full storage does (room to replace the saved entry, none for the slot).
 */
function noRecoverySlot() {
  const { getItem, setItem } = Storage.prototype;
  Storage.prototype.setItem = function (k, v) {
    if (k === "inbetween.recovery" && getItem.call(this, "test.noRecovery") !== null) {
      throw new DOMException("Failed to execute 'setItem' on 'Storage': the quota has been exceeded.", "QuotaExceededError");
    }
    return setItem.call(this, k, v);
  };
}
const slotFull = (p, full) => p.evaluate((full) => (full ? localStorage.setItem("test.noRecovery", "1") : localStorage.removeItem("test.noRecovery")), full);
/** Resolves once #save-state says "saved" (the autosave retries every 5 s). */
const savedAgain = (p) => p
  .waitForFunction(() => document.getElementById("save-state")?.textContent.trim() === "saved", null, { timeout: 8000, polling: 100 })
  .then(() => true, () => false);

test("review 3, defect 1: a share link, another tab's scene or an unreadable entry is never overwritten before the recovery slot holds it", async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 1280, height: 800 } });
  await ctx.addInitScript(noRecoverySlot);
  const p = prepare(await ctx.newPage());
  await p.goto(env.url);
  await ready(p);
  await addAt(p, 900, 560);
  const mine = await stored(p);
  const myScene = await scene(p);
  assert.equal(myScene.keys.length, 8);

  // (a) A link opened when the slot cannot be written: the saved scene stays saved, and the status says so.
  await slotFull(p, true);
  await p.goto(env.url + link(NATURAL));
  await ready(p);
  assert.equal((await scene(p)).kind, "natural", "the link's scene is open");
  assert.equal(await stored(p), mine, "the saved scene must not be overwritten while the recovery slot cannot keep it");
  const st = await status(p);
  await shot(p, "review3-link-slot-full");
  assert.doesNotMatch(st.text, /Recover\)? brings/, `Recover is not offered, so the status must not promise it: ${JSON.stringify(st.text)}`);
  assert.match(st.text, /not saved/i, `the status says the link's scene is not saved: ${JSON.stringify(st.text)}`);
  assert.equal(await shown(p, "#recover"), false);
  await p.click("#undo");
  assert.deepEqual(await scene(p), myScene, "Undo brings back the scene the page had");
  await p.click("#redo");
  // Room again: the retry keeps the old scene in the slot first, then saves the link's.
  await slotFull(p, false);
  assert.ok(await savedAgain(p), "once storage has room the link's scene is saved");
  assert.equal((await recovery(p))?.text, mine, "and the scene it replaced is in the recovery slot");
  assert.equal(JSON.parse(await stored(p)).animation.path.kind, "natural");
  await reload(p);
  await p.click("#recover");
  assert.deepEqual((await scene(p)).keys, myScene.keys, "Recover brings the old scene back after a reload");

  // (b) Another tab saves; this tab's next edit may not overwrite that scene until the slot holds it.
  const q = prepare(await ctx.newPage());
  await q.goto(env.url);
  await ready(q);
  await addAt(q, 60, 560);
  const theirs = await stored(q);
  await q.close();
  await slotFull(p, true);
  await addAt(p, 500, 40);
  assert.equal(await stored(p), theirs, "the other tab's scene stays saved while the slot cannot keep it");
  assert.match((await status(p)).text, /^Not saved/);
  await slotFull(p, false);
  assert.ok(await savedAgain(p));
  assert.equal((await recovery(p))?.text, theirs, "then the other tab's scene is kept for Recover");
  assert.equal((await recovery(p))?.reason, "other tab");

  // (c) An unreadable saved entry: not overwritten, and the note does not claim it is kept.
  await p.evaluate(() => localStorage.setItem("inbetween.scene", "{ broken"));
  await p.evaluate(() => localStorage.removeItem("inbetween.recovery"));
  await slotFull(p, true);
  await reload(p);
  const note = (await status(p)).text;
  assert.doesNotMatch(note, /Recover offers it/, `the slot is empty, so the note must not say Recover offers it: ${JSON.stringify(note)}`);
  await addAt(p, 900, 560);
  assert.equal(await stored(p), "{ broken", "an edit must not overwrite the unreadable entry while the slot cannot keep it");
  await slotFull(p, false);
  assert.ok(await savedAgain(p));
  assert.equal((await recovery(p))?.text, "{ broken", "then the unreadable entry is in the slot");
  assert.deepEqual(p.uncaught, []);
  await ctx.close();
});

test("review 3, defect 2: Ctrl+Z or Redo during a drag is ignored: the drag (of an added key or a moved one) and the history stay intact", async () => {
  const p = await fresh();
  await p.click("#play"); // paused
  const history = () => p.evaluate(() => [window.inbetween.store.history.past.length, window.inbetween.store.history.future.length]);
  await addAt(p, 60, 560); // an edit before: something for Undo to go back to
  const start = await scene(p);

  // (a) A key added by the press (none selected), dragged; Ctrl+Z mid-drag.
  await p.evaluate(() => (window.inbetween.store.selected = -1));
  await top(p);
  const [ax, ay] = await screen(p, 480, 560);
  await p.mouse.move(ax, ay);
  await p.mouse.down();
  await p.mouse.move(ax + 30, ay - 30, { steps: 4 });
  await p.keyboard.press(`${MOD}+z`);
  await p.mouse.move(ax + 60, ay - 60, { steps: 4 });
  await p.mouse.up();
  assert.deepEqual(p.uncaught, [], "no uncaught errors after Ctrl+Z mid-drag");
  const added = await scene(p);
  assert.equal(added.keys.length, start.keys.length + 1, "the added key stays");
  assert.deepEqual(await history(), [2, 0], "the drag is one undoable edit, and nothing else");
  await p.click("#undo");
  assert.deepEqual(await scene(p), start, "one Undo takes back the whole gesture");
  await p.click("#redo");
  assert.deepEqual(await scene(p), added);

  // (b) An existing key moved; Ctrl+Z and Ctrl+Shift+Z mid-drag.
  const k = added.keys[2];
  await top(p);
  const [kx, ky] = await screen(p, k.x, k.y);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.mouse.move(kx + 40, ky + 40, { steps: 4 });
  await p.keyboard.press(`${MOD}+z`);
  await p.keyboard.press(`${MOD}+Shift+z`);
  await p.mouse.move(kx + 80, ky + 60, { steps: 4 });
  await p.mouse.up();
  const moved = await scene(p);
  const scale = await p.evaluate(() => window.inbetween.view.scale);
  const [ex, ey] = [k.x + 80 / scale, k.y + 60 / scale];
  assert.ok(Math.abs(moved.keys[2].x - ex) < 1 && Math.abs(moved.keys[2].y - ey) < 1,
    `the key follows the pointer to the end: it is at (${moved.keys[2].x}, ${moved.keys[2].y}), the pointer at (${ex}, ${ey})`);
  assert.deepEqual(await history(), [3, 0]);
  await p.click("#undo");
  assert.deepEqual(await scene(p), added, "Undo takes back the move only");
  await p.click("#undo");
  assert.deepEqual(await scene(p), start);
  assert.deepEqual(p.uncaught, [], "no uncaught errors");
  await p.context().close();
});

test("review 3, defect 3: a click on the canvas gives it the keyboard, without scrolling the page", async () => {
  const p = await fresh();
  await p.click("#play"); // paused
  await p.click("#orient"); // the focus elsewhere first
  await p.click("#orient");
  const k = (await scene(p)).keys[2];
  await top(p);
  const [x, y] = await screen(p, k.x, k.y);
  await p.evaluate(() => window.scrollTo(0, 5));
  await p.mouse.click(x, y - 5);
  assert.equal(await p.evaluate(() => document.activeElement?.id), "stage", "the clicked canvas has the focus");
  assert.equal(await p.evaluate(() => window.scrollY), 5, "focusing it does not scroll the page");
  assert.equal(await p.evaluate(() => window.inbetween.store.selected), 2);
  await p.keyboard.press("ArrowRight");
  assert.equal((await scene(p)).keys[2].x, k.x + 1 / (await p.evaluate(() => window.inbetween.view.scale)), "an arrow nudges the clicked key");
  const n = (await scene(p)).keys.length;
  await p.keyboard.press("Delete");
  assert.equal((await scene(p)).keys.length, n - 1, "Delete removes it");
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

test("review 3, defect 4: arrow nudges and keys added off the board stop at its edge, as a drag does", async () => {
  const onBoard = (k) => k.x >= 0 && k.x <= BOARD.width && k.y >= 0 && k.y <= BOARD.height;
  const p = await fresh();
  await p.click("#play"); // paused
  await p.evaluate(() => {
    window.inbetween.store.selected = 1;
    document.getElementById("stage").focus();
  });
  for (let i = 0; i < 40; i++) await p.keyboard.press("Shift+ArrowUp");
  for (let i = 0; i < 120; i++) await p.keyboard.press("Shift+ArrowRight");
  const k = (await scene(p)).keys[1];
  assert.deepEqual([k.x, k.y], [BOARD.width, 0], `Shift+arrows stop at the board's corner; the key is at (${k.x}, ${k.y})`);
  await p.context().close();

  // On a phone the stage is taller than the board: a tap above it or below it adds a key at its edge.
  const q = await fresh({ width: 390, height: 844 });
  await q.click("#play");
  await top(q);
  const r = await q.evaluate(() => {
    const b = document.getElementById("stage").getBoundingClientRect();
    return { x: b.left, y: b.top, w: b.width, h: b.height };
  });
  await q.mouse.click(r.x + r.w / 2, r.y + 4);
  await q.evaluate(() => (window.inbetween.store.selected = -1)); // else the second tap deselects
  await q.mouse.click(r.x + r.w / 3, r.y + r.h - 4);
  const keys = (await scene(q)).keys;
  assert.equal(keys.length, 9, "the two taps added two keys");
  const off = keys.filter((k) => !onBoard(k));
  assert.deepEqual(off, [], "every key is on the board");
  assert.ok(keys.some((k) => k.y === 0) && keys.some((k) => k.y === BOARD.height), "the added keys are at the top and bottom edges");
  assert.deepEqual(q.uncaught, []);
  await q.context().close();
});

test("review 3, defect 5: an imported α the Knots select does not offer is shown; a tension between the slider's steps is set to one, and said", async () => {
  const p = await fresh();
  const cr = (alpha, tension) => doc({ path: { kind: "catmull-rom", points: [[100, 100], [300, 400], [600, 150], [800, 300]], alpha, tension }, duration: 3 });
  await p.setInputFiles("#import", file("review3-alpha.json", cr(0.3, 0.333)));
  await p.waitForFunction(() => /^Imported review3-alpha/.test(document.getElementById("status").textContent));
  await shot(p, "review3-alpha-tension", "#alpha");
  const s = await scene(p);
  assert.equal(s.alpha, 0.3, "α is kept as imported");
  assert.equal(await p.inputValue("#alpha"), "0.3", "the Knots select shows the scene's α");
  assert.match(await p.evaluate(() => { const e = document.getElementById("alpha"); return e.options[e.selectedIndex]?.textContent ?? ""; }), /0\.3/);
  assert.equal(s.tension, 0.35, "the tension is set to the slider's nearest step");
  assert.equal(await p.inputValue("#tension"), "0.35");
  assert.equal(await text(p, "#tension-value"), "0.35");
  const st = await status(p);
  assert.match(st.text, /Tension.*0\.333.*0\.35/, `the status says so: ${JSON.stringify(st.text)}`);
  // A standard α again, then back to the imported one from the select (as custom eases are).
  await p.selectOption("#alpha", "0.5");
  assert.equal((await scene(p)).alpha, 0.5);
  await p.selectOption("#alpha", "0.3");
  assert.equal((await scene(p)).alpha, 0.3);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});

test("review 3: a scene opened with keys beyond the board says so, and keeps them", async () => {
  const p = await fresh();
  const far = doc({ path: { kind: "natural", points: [[1e10, 1e10], [1e10 + 300, 1e10 + 200], [1e10 + 600, 1e10]] }, duration: 3 });
  await clearStatus(p);
  await p.setInputFiles("#import", file("review3-far.json", far));
  await p.waitForFunction(() => /^Imported review3-far/.test(document.getElementById("status").textContent));
  const st = (await status(p)).text;
  assert.match(st, /Keys: none of the 3 keys is on the board \(0–960 × 0–600\)/, st);
  assert.match(st, /one is at 1e10, 1e10/, st);
  assert.equal((await scene(p)).keys[0].x, 1e10, "the keys are kept where they are");
  assert.match(st, /the stage zooms to fit the scene/, st);
  // The view fits them: every key is on the canvas, well apart.
  const onCanvas = await p.evaluate(() => {
    const { view, store } = window.inbetween;
    return store.scene.keys.map((k) => view.toScreen(k.x, k.y)).map(([x, y]) => x >= 0 && y >= 0 && x <= view.canvas.clientWidth && y <= view.canvas.clientHeight);
  });
  assert.deepEqual(onCanvas, [true, true, true], "the fitted view shows every key");
  // At 1e10 the canvas cannot draw it exactly, and the stage says so.
  await p.waitForFunction(() => /^cannot draw exactly [\d.e+]+ px from the canvas's origin \(single precision\); the numbers are kept$/.test(window.inbetween.drawErrors?.stage ?? ""));
  await shot(p, "review3-far-keys");
  // Far, but within what the canvas draws: fitted and drawn.
  const near = doc({ path: { kind: "natural", points: [[1e5, 1e5], [1e5 + 300, 1e5 + 200], [1e5 + 600, 1e5]] }, duration: 3 });
  await p.setInputFiles("#import", file("review3-near.json", near));
  await p.waitForFunction(() => /^Imported review3-near/.test(document.getElementById("status").textContent));
  const [inked, errors] = await p.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => {
    const { view, store } = window.inbetween;
    // The curve's own pixels: near the screen points of its samples.
    const d = view.ctx.getImageData(0, 0, view.canvas.width, view.canvas.height).data;
    const s = store.curve.sample(40);
    let n = 0;
    for (let i = 0; i < s.length; i += 2) {
      const [x, y] = view.toScreen(s[i], s[i + 1]).map((v) => Math.round(v * view.dpr));
      if (x >= 0 && y >= 0 && x < view.canvas.width && y < view.canvas.height) n += d[4 * (y * view.canvas.width + x) + 3] > 0;
    }
    done([n, { ...window.inbetween.drawErrors }]);
  }))));
  assert.deepEqual(errors, {}, "nothing failed to draw");
  assert.ok(inked >= 36, `the fitted scene at 1e5 is drawn where its curve is (${inked} of 40 samples inked)`);
  await shot(p, "review3-fitted-1e5");
  // Some off, some on: counted.
  const some = doc({ path: { kind: "natural", points: [[100, 100], [300, 400], [2000, 150]] }, duration: 3 });
  await p.setInputFiles("#import", file("review3-some.json", some));
  await p.waitForFunction(() => /^Imported review3-some/.test(document.getElementById("status").textContent));
  assert.match((await status(p)).text, /Keys: 1 of 3 keys is not on the board/);
  await p.close();
});

test("review 4: Enter adds a key on the board; a key opened beyond it moves by the step; tension is noted only where it is used", async () => {
  const p = await fresh();
  await p.click("#play"); // paused
  // Key 3 at the top-right corner, key 4 at the bottom-right one: the curve between them bulges past the edge.
  await p.evaluate(() => document.getElementById("stage").focus());
  for (const [i, keys] of [[3, ["Shift+ArrowUp", "Shift+ArrowRight"]], [4, ["Shift+ArrowDown", "Shift+ArrowRight"]]]) {
    await p.evaluate((i) => { window.inbetween.store.selected = i; }, i);
    for (let n = 0; n < 40; n++) for (const k of keys) await p.keyboard.press(k);
  }
  await p.evaluate(() => { window.inbetween.store.selected = 3; });
  await p.keyboard.press("Enter");
  const keys = (await scene(p)).keys;
  assert.equal(keys.length, 8, "Enter added a key");
  const bad = keys.filter((k) => !(k.x >= 0 && k.x <= BOARD.width && k.y >= 0 && k.y <= BOARD.height));
  assert.deepEqual(bad, [], "every key is on the board");
  // A scene far beyond the board: a nudge moves its key by the step, not onto the board.
  const far = doc({ path: { kind: "natural", points: [[1e10, 1e10], [1e10 + 300, 1e10 + 200], [1e10 + 600, 1e10]] }, duration: 3 });
  await p.setInputFiles("#import", file("review4-far.json", far));
  await p.waitForFunction(() => /^Imported review4-far/.test(document.getElementById("status").textContent));
  await p.evaluate(() => { window.inbetween.store.selected = 0; document.getElementById("stage").focus(); });
  await p.keyboard.press("ArrowLeft");
  const k = (await scene(p)).keys[0];
  assert.ok(k.x < 1e10 && k.x > 1e10 - 100 && k.y === 1e10, `the far key moved by the step, to (${k.x}, ${k.y})`);
  // A Bézier scene carrying an unused tension gets no note about it.
  const bez = doc({ path: { kind: "bezier", points: [[100, 100], [200, 50], [300, 50], [400, 100]], alpha: 0.3, tension: 0.333 }, duration: 3 });
  await p.setInputFiles("#import", file("review4-bezier.json", bez));
  await p.waitForFunction(() => /^Imported review4-bezier/.test(document.getElementById("status").textContent));
  assert.doesNotMatch((await status(p)).text, /Tension/);
  assert.deepEqual(p.uncaught, []);
  await p.context().close();
});
