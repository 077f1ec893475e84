// Monkey test of the playground: for a bounded time, at a desktop (1280×800) and a phone
// (390×844) viewport, random clicks, drags and wheel turns on the canvas, the timeline and
// the 3D view, random key presses wherever the focus is, random values in every control of
// the panel (out of range, negative, huge, empty and text in number fields), the tour, the
// ease gallery and the overlay toggles. After every action the invariants are checked: no
// uncaught error and no console error; the frame loop keeps running (the frame counter
// moves on over every 500 ms); every control shows the state in force (the scene's fields,
// the overlays, play/pause, Undo/Redo against `store.history`, the selected key's fields);
// the scene stays valid (the core builds it) with at least its kind's fewest keys; the
// address never holds a scene link; a part of the frame that fails (drawn in place, listed
// in `window.inbetween.drawErrors`) fails on what was asked, never on a TypeError of the page.
//
// Defaults: MONKEY_MS=60000 (split between the two viewports), MONKEY_SEED=7. A long run:
//   MONKEY_MS=1800000 MONKEY_SEED=$RANDOM node --test --test-concurrency=1 tests/js/monkey.test.mjs
// A failure prints the seed, the viewport and the last 30 actions; the same seed replays the
// same choices (timing can still differ). Screenshots: test-results/screenshots/monkey-*.png.
// For diagnosis only: MONKEY_IGNORE=<regex> logs the violations it matches instead of failing,
// MONKEY_VERBOSE=1 logs every action.
import { mulberry32 } from "./random.mjs";
import { test, before, after } from "node:test";
import { open, shot } from "./browser.mjs";

const SEED = Number(process.env.MONKEY_SEED ?? 7) >>> 0;
const MS = Number(process.env.MONKEY_MS ?? 60000);
const VERBOSE = !!process.env.MONKEY_VERBOSE;
/** For diagnosis only: violations matching this pattern are logged, not failed. */
const IGNORE = process.env.MONKEY_IGNORE ? new RegExp(process.env.MONKEY_IGNORE) : null;

let env;
before(async () => (env = await open()));
after(() => env?.close());


const KEYS = ["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "Shift+ArrowLeft", "Shift+ArrowRight", "Shift+ArrowUp",
  "Shift+ArrowDown", "Delete", "Backspace", "Enter", "[", "]", " ", "Escape", "Tab", "Shift+Tab", "Control+z",
  "Control+Shift+Z", "Control+y", "Home", "End", "+", "Insert", ..."0123456789"];
/** Messages of the page's own slips, as opposed to the core's refusals. */
const PROGRAMMING = /is not a function|is not defined|Cannot read propert|Cannot set propert|is not iterable|Maximum call stack|has been freed|null pointer/;
const WEIRD = ["", "-5", "0", "-0.0001", "1e9", "1e308", "99999", "3600.5", "0.05", "10.5", "NaN", "abc", "Infinity",
  "1e-9", "-720", "123456789", "0.1", "3600", " 7 ", "2e2"];

/** The invariants, checked in the page: a list of what is wrong (empty when all hold). */
async function invariants(p) {
  return p.evaluate(async () => {
    // After the next frame: what the frame loop itself shows (the play button, the marks)
    // has caught up with the last action.
    await new Promise((r) => requestAnimationFrame(() => r()));
    const app = window.inbetween;
    const bad = [];
    if (!app?.store) return { bad: ["window.inbetween.store is missing"], frames: -1, now: performance.now() };
    const { store, overlays } = app;
    const s = store.scene;
    const $ = (id) => document.getElementById(id);
    const focused = (el) => document.activeElement === el;
    const want = (name, shown, inForce) => {
      if (shown !== inForce) bad.push(`${name} shows ${JSON.stringify(shown)}, the state in force is ${JSON.stringify(inForce)}`);
    };
    want("#kind", $("kind").value, s.kind);
    want("#closed", $("closed").checked, s.closed);
    want("#clamped", $("clamped").checked, s.clamped);
    if ([...$("alpha").options].some((o) => o.value === String(s.alpha))) want("#alpha", $("alpha").value, String(s.alpha));
    if (!focused($("tension")) && store.dragStart === null) want("#tension", Number($("tension").value), s.tension);
    if (!focused($("duration"))) want("#duration", Number($("duration").value), s.duration);
    if (!focused($("duration")) && $("duration").value.trim() === "") bad.push("#duration is empty");
    want("#speed", $("speed").value, s.speed);
    want("#ease", $("ease").value, JSON.stringify(s.ease));
    want("#loop", $("loop").value, s.loop);
    want("#orient", $("orient").checked, s.orient === "path");
    want("#undo disabled", $("undo").disabled, store.history.past.length === 0);
    want("#redo disabled", $("redo").disabled, store.history.future.length === 0);
    want("#play aria-pressed", $("play").getAttribute("aria-pressed"), String(store.playing));
    want("#play text", $("play").textContent.trim(), store.playing ? "Pause" : "Play");
    const i = store.selected;
    if (!(Number.isInteger(i) && i >= -1 && i < s.keys.length)) bad.push(`the selected key ${i} is not one of the ${s.keys.length} keys`);
    want("#key-fields disabled", $("key-fields").disabled, i < 0);
    if (i >= 0 && i < s.keys.length) {
      const k = s.keys[i];
      const angle = $("key-angle"), scale = $("key-scale");
      if (!focused(angle) && !(Math.abs(Number(angle.value) - (k.angle * 180) / Math.PI) <= 0.051 && angle.value !== "")) {
        bad.push(`#key-angle shows ${JSON.stringify(angle.value)}, key ${i}'s angle is ${(k.angle * 180) / Math.PI}°`);
      }
      if (!focused(scale)) want("#key-scale", scale.value === "" ? "" : Number(scale.value), k.scale);
    }
    for (const box of document.querySelectorAll("[data-overlay]")) want(`overlay ${box.dataset.overlay}`, box.checked, !!overlays.show.on[box.dataset.overlay]);
    want("#ghost-kind", $("ghost-kind").value, overlays.show.ghost);
    want("#fps", $("fps").value, String(overlays.show.fps));
    // The scene is one the core builds, with at least its kind's fewest keys.
    if (!store.animation || !store.curve) bad.push("store.animation or store.curve is missing");
    try {
      const { toDocument } = await import(new URL("js/scene.js", document.baseURI).href);
      new store.core.Animation(toDocument(s).animation).free();
    } catch (e) {
      bad.push(`the scene is not valid: ${e.message}`);
    }
    const min = s.closed ? (s.kind === "bezier" ? 2 : 3) : s.kind === "bspline" && !s.clamped ? 4 : 2;
    if (s.keys.length < min) bad.push(`${s.keys.length} keys, fewer than the ${min} a ${s.closed ? "closed " : ""}${s.kind} needs`);
    if (location.hash.startsWith("#scene=")) bad.push("the address holds a scene link");
    // Once, at the end: Play. (Checked over two observations: a frame may not have run yet.)
    const ended = s.loop === "once" && store.playing && store.time > s.duration + 1e-9;
    return {
      bad,
      ended,
      frames: app.frames,
      now: performance.now(),
      drawErrors: app.drawErrors ? Object.entries(app.drawErrors).map(([k, v]) => `${k}: ${v}`) : [],
      keys: s.keys.length,
      kind: s.kind,
    };
  });
}

async function monkey(viewport, ms, seed) {
  const rng = mulberry32(seed);
  const int = (n) => Math.floor(rng() * n);
  const pick = (a) => a[int(a.length)];
  const chance = (q) => rng() < q;
  const context = await env.browser.newContext({ viewport: { width: viewport.width, height: viewport.height }, deviceScaleFactor: viewport.dpr, acceptDownloads: true });
  const p = await context.newPage();
  p.setDefaultTimeout(1500);
  p.setDefaultNavigationTimeout(30000);
  const errors = [];
  p.on("pageerror", (e) => errors.push(`pageerror: ${e}`));
  p.on("console", (m) => m.type() === "error" && errors.push(`console error: ${m.text()}`));
  await p.goto(env.url);
  await p.waitForFunction(() => window.inbetween?.frames > 2, null, { timeout: 15000 });
  await p.evaluate(() => localStorage.clear());

  const log = [];
  const drawErrors = new Set();
  const counts = {};
  let actions = 0;
  let skipped = 0;
  const act = (text) => {
    log.push(text);
    if (log.length > 30) log.shift();
    if (VERBOSE) console.log(`${viewport.name} ${text}`);
  };
  const t0 = Date.now();
  const elapsed = () => ((Date.now() - t0) / 1000).toFixed(1);

  /** The box of an element, scrolled into view; null when it is not shown. */
  const box = async (selector) => {
    const el = p.locator(selector).first();
    if (!(await el.isVisible().catch(() => false))) return null;
    await el.scrollIntoViewIfNeeded().catch(() => {});
    return el.boundingBox();
  };
  const inBox = (b, fx = rng(), fy = rng()) => [b.x + fx * b.width, b.y + fy * b.height];

  /** The panel's visible, enabled controls: [selector-ish description, index in the list]. */
  const CONTROLS = "aside.panel select, aside.panel input:not([type=file]):not([readonly]), aside.panel button, aside.panel summary";
  const controls = () =>
    p.evaluate((sel) => [...document.querySelectorAll(sel)].map((el, i) => ({
      i,
      tag: el.tagName.toLowerCase(),
      type: el.type ?? "",
      id: el.id || el.dataset.overlay || el.dataset.ease || el.textContent.trim().slice(0, 20),
      shown: !!el.checkVisibility?.() && !el.disabled && !el.closest("fieldset:disabled"),
      options: el.tagName === "SELECT" ? [...el.options].map((o) => o.value) : null,
      min: el.min, max: el.max,
    })).filter((c) => c.shown), CONTROLS);

  const ACTIONS = [
    ["canvas click", 10, async () => {
      const b = await box("#stage");
      if (!b) return "no stage";
      const [x, y] = inBox(b);
      act(`click the canvas at ${Math.round(x - b.x)},${Math.round(y - b.y)}`);
      await p.mouse.click(x, y);
    }],
    ["canvas drag", 10, async () => {
      const b = await box("#stage");
      if (!b) return "no stage";
      // From a key (or a handle) half the time, else from anywhere.
      const from = chance(0.5)
        ? await p.evaluate((u) => {
          const { store, view } = window.inbetween;
          const r = view.canvas.getBoundingClientRect();
          const s = store.scene;
          const pts = [...s.keys.map((k) => [k.x, k.y]), ...(s.handles ?? []).flat()];
          const q = pts[Math.floor(u * pts.length)];
          const [sx, sy] = view.toScreen(q[0], q[1]);
          return [r.left + sx, r.top + sy];
        }, rng())
        : inBox(b);
      const to = chance(0.1) ? [from[0] + (rng() - 0.5) * 2000, from[1] + (rng() - 0.5) * 2000] : inBox(b);
      const steps = 2 + int(6);
      act(`drag on the canvas from ${from.map(Math.round)} to ${to.map(Math.round)} in ${steps} steps`);
      await p.mouse.move(from[0], from[1]);
      await p.mouse.down();
      await p.mouse.move(to[0], to[1], { steps });
      await p.mouse.up();
    }],
    ["wheel", 2, async () => {
      const b = await box(pick(["#stage", "#track", "#view3d"]));
      if (!b) return "not shown";
      const [x, y] = inBox(b);
      const dy = (rng() - 0.5) * 800;
      act(`wheel ${Math.round(dy)} at ${Math.round(x)},${Math.round(y)}`);
      await p.mouse.move(x, y);
      await p.mouse.wheel(0, dy);
    }],
    ["track", 5, async () => {
      const b = await box("#track");
      if (!b) return "no track";
      const [x, y] = inBox(b, rng(), 0.5);
      const to = inBox(b, rng() * 1.4 - 0.2, 0.5);
      act(`scrub the track from ${Math.round(x - b.x)} to ${Math.round(to[0] - b.x)}`);
      await p.mouse.move(x, y);
      await p.mouse.down();
      await p.mouse.move(to[0], to[1], { steps: 3 });
      await p.mouse.up();
    }],
    ["mark", 4, async () => {
      const n = await p.locator("#marks .mark").count();
      if (!n) return "no marks";
      const j = int(n);
      const b = await box(`#marks .mark >> nth=${j}`);
      if (!b) return "mark not shown";
      const dx = (rng() - 0.5) * 400;
      act(`drag key-time mark ${j} by ${Math.round(dx)} px`);
      await p.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
      await p.mouse.down();
      await p.mouse.move(b.x + b.width / 2 + dx, b.y + b.height / 2 + (rng() - 0.5) * 40, { steps: 4 });
      await p.mouse.up();
    }],
    ["3d", 2, async () => {
      const b = await box("#view3d");
      if (!b) return "no 3D view";
      const [x, y] = inBox(b);
      const [u, v] = inBox(b);
      act(`orbit the 3D view from ${Math.round(x - b.x)},${Math.round(y - b.y)} to ${Math.round(u - b.x)},${Math.round(v - b.y)}`);
      await p.mouse.move(x, y);
      await p.mouse.down();
      await p.mouse.move(u, v, { steps: 3 });
      await p.mouse.up();
    }],
    ["plot", 1, async () => {
      const b = await box(pick(["#plot-blend", "#plot-motion", "#plot-ease"]));
      if (!b) return "no plot";
      const [x, y] = inBox(b);
      act(`click a plot at ${Math.round(x)},${Math.round(y)}`);
      await p.mouse.click(x, y);
    }],
    ["key", 16, async () => {
      const where = pick(["#stage", "#stage", "#stage", "#track", "#track", "body", "control", "mark"]);
      let target = where;
      if (where === "control") {
        const c = await controls();
        if (!c.length) return "no control";
        const one = pick(c);
        target = `${CONTROLS} >> nth=${one.i}`;
        act(`focus the control ${one.tag}#${one.id}`);
      } else if (where === "mark") {
        const n = await p.locator("#marks .mark").count();
        if (!n) return "no marks";
        target = `#marks .mark >> nth=${int(n)}`;
      }
      const key = pick(KEYS);
      const keyCount = chance(0.2) ? 2 + int(8) : 1;
      act(`press ${JSON.stringify(key)}${keyCount > 1 ? ` ×${keyCount}` : ""} on ${where}`);
      if (where === "body") await p.evaluate(() => document.activeElement?.blur());
      else await p.locator(target).first().focus();
      for (let k = 0; k < keyCount; k++) await p.keyboard.press(key);
    }],
    ["control", 22, async () => {
      const c = (await controls()).filter((x) => x.tag !== "button" && x.tag !== "summary");
      if (!c.length) return "no control";
      const one = pick(c);
      const el = p.locator(`${CONTROLS} >> nth=${one.i}`);
      if (one.tag === "select") {
        const v = pick(one.options);
        act(`select ${JSON.stringify(v)} in #${one.id}`);
        await el.selectOption(v);
      } else if (one.type === "checkbox") {
        act(`toggle ${one.id}`);
        await el.click({ force: true });
      } else if (one.type === "range") {
        const lo = Number(one.min), hi = Number(one.max);
        const v = chance(0.8) ? lo + rng() * (hi - lo) : (rng() - 0.5) * 10 * (hi - lo);
        act(`set the slider #${one.id} to ${v}`);
        await el.fill(String(v));
      } else {
        const v = chance(0.6) ? pick(WEIRD) : String(Math.round((rng() - 0.3) * 10 ** int(6) * 100) / 100);
        const then = pick(["Enter", "Tab", "nothing", "Enter"]);
        act(`type ${JSON.stringify(v)} in #${one.id}, then ${then}`);
        // Typed as a person types (the browser keeps out what a number field cannot hold).
        await el.focus();
        await p.keyboard.press("Control+a");
        if (v === "") await p.keyboard.press("Backspace");
        else await p.keyboard.type(v);
        if (then !== "nothing") await el.press(then);
      }
    }],
    ["button", 9, async () => {
      const c = (await controls()).filter((x) => x.tag === "button" && !x.id.startsWith?.("tour") && !/^\{|^"/.test(x.id));
      if (!c.length) return "no button";
      const one = pick(c);
      act(`click the button ${one.id}`);
      await p.locator(`${CONTROLS} >> nth=${one.i}`).click({ force: true });
    }],
    ["play", 3, async () => {
      act("click Play/Pause");
      await p.click("#play", { force: true });
    }],
    ["tour", 4, async () => {
      const which = pick(["#tour-start", "#tour-next", "#tour-next", "#tour-next", "#tour-prev"]);
      if (!(await p.locator(which).isVisible()) || (await p.locator(which).isDisabled())) return `${which} not available`;
      act(`tour: click ${which}`);
      await p.click(which, { force: true });
    }],
    ["gallery", 3, async () => {
      if (!(await p.evaluate(() => document.querySelector("details.gallery").open))) {
        act("open the ease gallery");
        await p.click("details.gallery > summary", { force: true });
        return null;
      }
      const n = await p.locator("#ease-gallery button").count();
      const j = int(n);
      act(`ease gallery: pick ease ${j}`);
      await p.locator("#ease-gallery button").nth(j).click({ force: true });
    }],
    ["overlay", 5, async () => {
      const names = await p.evaluate(() => [...document.querySelectorAll("[data-overlay]")].map((b) => b.dataset.overlay));
      const o = pick(names);
      act(`toggle the overlay ${o}`);
      await p.locator(`[data-overlay="${o}"]`).click({ force: true });
    }],
    ["wait", 2, async () => {
      const ms = 100 + int(600);
      act(`wait ${ms} ms`);
      await p.waitForTimeout(ms);
    }],
  ];
  const total = ACTIONS.reduce((s, a) => s + a[1], 0);
  const choose = () => {
    let r = rng() * total;
    for (const a of ACTIONS) if ((r -= a[1]) < 0) return a;
    return ACTIONS[0];
  };

  const failure = async (what) => {
    await shot(p, `monkey-${viewport.name}-failure`).catch(() => {});
    await context.close();
    throw new Error([
      `monkey (${viewport.name} ${viewport.width}×${viewport.height}) failed after ${elapsed()} s and ${actions} actions (MONKEY_SEED=${SEED}):`,
      ...what.map((w) => `  ${w}`),
      `replay: MONKEY_SEED=${SEED} MONKEY_MS=${MS} node --test --test-concurrency=1 tests/js/monkey.test.mjs`,
      "last actions:",
      ...log.map((l) => `  ${l}`),
    ].join("\n"));
  };

  let window0 = null; // [page time, frames] at the start of the current 500 ms window
  let ended = 0;
  const seen = new Set();
  const shots = new Set([0.3, 0.6, 0.9]);
  while (Date.now() - t0 < ms) {
    const [name, , run] = choose();
    counts[name] = (counts[name] ?? 0) + 1;
    let skip = null;
    try {
      skip = await run();
    } catch (e) {
      // The monkey's own miss (a control that went away, a timeout on a hidden element).
      skip = `action not done: ${String(e.message).split("\n")[0]}`;
    }
    if (skip) {
      skipped++;
      if (VERBOSE) console.log(`  (${skip})`);
    }
    actions++;
    const inv = await invariants(p);
    const bad = [...errors, ...inv.bad];
    for (const d of inv.drawErrors) {
      drawErrors.add(d);
      // A part may fail on what the person asked for (its message drawn in place), but not on a
      // slip of the page's own code.
      if (PROGRAMMING.test(d)) bad.push(`a part of the frame fails on the page's own code: ${d}`);
    }
    if (window0 === null || inv.frames < window0[1]) window0 = [inv.now, inv.frames];
    else if (inv.now - window0[0] >= 500) {
      if (inv.frames <= window0[1]) bad.push(`the frame loop stopped: ${inv.frames} frames, none in the last ${Math.round(inv.now - window0[0])} ms`);
      window0 = [inv.now, inv.frames];
    }
    ended = inv.ended ? ended + 1 : 0;
    if (ended >= 2) bad.push("loop once reached the end but #play still says Pause (playing)");
    const ignored = IGNORE ? bad.filter((b) => IGNORE.test(b)) : [];
    for (const b of ignored) if (!seen.has(b)) seen.add(b) && console.log(`monkey ${viewport.name}: ignored: ${b}`);
    const real = bad.filter((b) => !ignored.includes(b));
    if (real.length) await failure(real);
    const f = (Date.now() - t0) / ms;
    for (const at of shots) {
      if (f >= at) {
        shots.delete(at);
        await p.evaluate(() => document.getElementById("stage").scrollIntoView({ block: "start" }));
        await shot(p, `monkey-${viewport.name}-${Math.round(at * 100)}`);
      }
    }
  }
  const per = Object.entries(counts).map(([k, n]) => `${k} ${n}`).join(", ");
  console.log(`monkey ${viewport.name}: ${actions} actions in ${elapsed()} s (${skipped} not done), seed ${SEED}; ${per}`);
  if (drawErrors.size) console.log(`monkey ${viewport.name}: parts that failed to draw (shown in place): ${[...drawErrors].slice(0, 10).join(" | ")}`);
  await context.close();
}

const VIEWPORTS = [
  { name: "desktop", width: 1280, height: 800, dpr: 1 },
  { name: "phone", width: 390, height: 844, dpr: 2 },
];

for (const [k, viewport] of VIEWPORTS.entries()) {
  test(`monkey at ${viewport.name} ${viewport.width}×${viewport.height} for ${Math.round(MS / VIEWPORTS.length / 1000)} s (seed ${SEED})`, { timeout: MS + 120000 }, async () => {
    await monkey(viewport, MS / VIEWPORTS.length, SEED + k);
  });
}
