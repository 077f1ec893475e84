// End-to-end: the attributes and events of <inbetween-player> for course pages (overlays,
// paused/autoplay, loop, t, editable, hide, tour-step, theme, width/height; play, pause,
// timeupdate, change), and embed.html's query parameters of the same names. Each player is
// added to a course page (players.html) as an author would write it.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

async function course({ width = 1000, height = 900, colorScheme = "light" } = {}) {
  const ctx = await env.browser.newContext({ viewport: { width, height }, colorScheme });
  const p = await ctx.newPage();
  p.errors = [];
  p.on("console", (m) => m.type() === "error" && p.errors.push(m.text()));
  p.on("pageerror", (e) => p.errors.push(String(e)));
  await p.goto(env.url + "players.html");
  await p.evaluate(() => customElements.whenDefined("inbetween-player"));
  // Only the players a test adds.
  await p.evaluate(() => document.querySelectorAll("inbetween-player").forEach((e) => e.remove()));
  return p;
}

let count = 0;
/** Add `<inbetween-player ...attrs>` to the page; resolves to its id once it has drawn (or failed). */
async function add(p, attrs) {
  const id = `p${++count}`;
  await p.evaluate(([id, attrs]) => {
    const el = document.createElement("inbetween-player");
    el.id = id;
    el.events = [];
    for (const type of ["play", "pause", "timeupdate", "change"]) el.addEventListener(type, (e) => el.events.push({ type, detail: e.detail ?? null }));
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.querySelector("main").append(el);
  }, [id, attrs]);
  await p.waitForFunction((id) => {
    const el = document.getElementById(id);
    return el.state || !el.shadowRoot.querySelector(".error").hidden;
  }, id);
  return id;
}

const player = (p, id, f, arg) => p.evaluate(([id, f, arg]) => new Function("el", "arg", `return (${f})(el, arg)`)(document.getElementById(id), arg), [id, String(f), arg]);
const error = (p, id) => player(p, id, (el) => el.shadowRoot.querySelector(".error").textContent);
const events = (p, id, type) => player(p, id, (el, type) => el.events.filter((e) => e.type === type), type);

/** [r, g, b, a] of the player's canvas at world point (x, y). */
const pixel = (p, id, x, y) => player(p, id, (el, [x, y]) => {
  const c = el.shadowRoot.querySelector("canvas");
  const [sx, sy] = el.view.toScreen(x, y);
  return [...c.getContext("2d").getImageData(Math.round(sx * el.view.dpr), Math.round(sy * el.view.dpr), 1, 1).data];
}, [x, y]);
const near = (rgba, hex) => {
  const [r, g, b] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  return rgba[3] > 200 && Math.hypot(rgba[0] - r, rgba[1] - g, rgba[2] - b) < 60;
};
/** The canvas's drawn (non-transparent) pixels. */
const inked = (p, id) => player(p, id, (el) => {
  const c = el.shadowRoot.querySelector("canvas");
  return c.getContext("2d").getImageData(0, 0, c.width, c.height).data.filter((v, i) => i % 4 === 3 && v > 0).length;
});
const frames = (p, n = 3) => p.evaluate((n) => new Promise((done) => { let k = 0; const f = () => (++k >= n ? done() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);

test("overlays: each one named is on and draws; curvature names the tangent overlay; an unknown one is named", async () => {
  const p = await course();
  const plain = await add(p, { scene: "scenes/wave.json", paused: "" });
  const drawn = await add(p, { scene: "scenes/wave.json", paused: "", overlays: "polygon, curvature,onion" });
  await frames(p);
  assert.deepEqual(await player(p, drawn, (el) => Object.keys(el.overlays.show.on).filter((k) => el.overlays.show.on[k])), ["polygon", "frenet", "onion"]);
  assert.ok((await inked(p, drawn)) > 1.5 * (await inked(p, plain)), "the overlays add to the drawing");
  await player(p, drawn, (el) => el.setAttribute("overlays", "polygon,tangents"));
  assert.equal(await error(p, drawn), "overlays: unknown tangents; expected some of polygon, decasteljau, subdivision, continuity, frenet, ghost, onion, curvature");
  assert.deepEqual(await player(p, drawn, (el) => Object.keys(el.overlays.show.on).filter((k) => el.overlays.show.on[k])), ["polygon"], "the known ones still apply");
  await player(p, drawn, (el) => el.removeAttribute("overlays"));
  assert.equal(await error(p, drawn), "");
  await shot(p, "player-overlays");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("paused and autoplay, play() and pause(): the time stands or moves, and each change is an event", async () => {
  const p = await course();
  const id = await add(p, { scene: "scenes/loop.json", paused: "" });
  await p.waitForTimeout(300);
  assert.equal((await player(p, id, (el) => el.state)).time, 0, "paused from the start");
  assert.equal(await player(p, id, (el) => el.shadowRoot.querySelector("[data-control=play]").textContent), "Play");
  await player(p, id, (el) => el.shadowRoot.querySelector("[data-control=play]").click());
  await p.waitForTimeout(300);
  assert.ok((await player(p, id, (el) => el.state)).time > 0.1, "plays after the button");
  await player(p, id, (el) => el.pause());
  const t = (await player(p, id, (el) => el.state)).time;
  await p.waitForTimeout(200);
  assert.equal((await player(p, id, (el) => el.state)).time, t, "pause() stops it");
  await player(p, id, (el) => el.removeAttribute("paused"));
  await p.waitForTimeout(200);
  assert.ok((await player(p, id, (el) => el.state)).time > t, "removing paused plays");
  await player(p, id, (el) => el.setAttribute("paused", ""));
  assert.deepEqual((await player(p, id, (el) => el.events.filter((e) => e.type === "play" || e.type === "pause"))).map((e) => e.type), ["play", "pause", "play", "pause"]);
  // autoplay is the default, and says so.
  const auto = await add(p, { scene: "scenes/loop.json", autoplay: "" });
  await p.waitForTimeout(300);
  assert.ok((await player(p, auto, (el) => el.state)).time > 0.1);
  assert.deepEqual(await events(p, auto, "pause"), [], "no pause event for a player that plays");
  await p.context().close();
});

test("t, loop and timeupdate: the start time, a loop that plays once stops at the end, each frame's time", async () => {
  const p = await course();
  const id = await add(p, { scene: "scenes/loop.json", paused: "", t: "1.5" });
  assert.equal((await player(p, id, (el) => el.state)).time, 1.5);
  assert.equal(await player(p, id, (el) => el.shadowRoot.querySelector("[data-control=scrub]").value), String(1.5 / (await player(p, id, (el) => el.scene.duration))), "the scrub shows it");
  const d = await player(p, id, (el) => el.scene.duration);
  await player(p, id, (el, t) => { el.setAttribute("loop", "once"); el.setAttribute("t", String(t)); el.play(); }, d - 0.1);
  assert.equal(await player(p, id, (el) => el.scene.loop), "once", "the attribute over the scene's repeat");
  await p.waitForTimeout(500);
  const end = await player(p, id, (el) => ({ time: el.state.time, playing: el.playing }));
  assert.deepEqual(end, { time: d, playing: false }, "stopped at the end");
  const ups = await events(p, id, "timeupdate");
  assert.ok(ups.length >= 3, `${ups.length} timeupdates`);
  assert.ok(ups.every((e, i) => i === 0 || e.detail.time !== ups[i - 1].detail.time), "one per change of time");
  assert.equal(ups.at(-1).detail.time, d);
  assert.equal((await events(p, id, "pause")).length, 1, "the end is a pause");
  // Its own loop again once the attribute goes.
  await player(p, id, (el) => el.removeAttribute("loop"));
  assert.equal(await player(p, id, (el) => el.scene.loop), "repeat");
  for (const [name, value, message] of [["t", "soon", 't: must be a number in [0, 1000000000] s, got "soon"'], ["loop", "twice", 'loop: must be one of once, repeat, pingpong, got "twice"']]) {
    await player(p, id, (el, [name, value]) => el.setAttribute(name, value), [name, value]);
    assert.equal(await error(p, id), message);
    await player(p, id, (el, name) => el.removeAttribute(name), name);
  }
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("editable: a key dragged with the mouse moves, a change event carries the scene, Reset brings back the original", async () => {
  const p = await course();
  const fixed = await add(p, { scene: "scenes/wave.json", paused: "" });
  const id = await add(p, { scene: "scenes/wave.json", paused: "", editable: "" });
  const drag = async (id, dx, dy) => {
    const [x, y] = await player(p, id, (el) => {
      const r = el.shadowRoot.querySelector("canvas").getBoundingClientRect();
      const [sx, sy] = el.view.toScreen(el.scene.keys[1].x, el.scene.keys[1].y);
      return [r.left + sx, r.top + sy];
    });
    await p.mouse.move(x, y);
    await p.mouse.down();
    await p.mouse.move(x + dx / 2, y + dy / 2, { steps: 3 });
    await p.mouse.move(x + dx, y + dy, { steps: 3 });
    await p.mouse.up();
  };
  const key = (id) => player(p, id, (el) => ({ x: el.scene.keys[1].x, y: el.scene.keys[1].y }));
  const before = await key(fixed);
  await p.evaluate(() => window.scrollTo(0, 0));
  await drag(fixed, 40, 30);
  assert.deepEqual(await key(fixed), before, "not editable: the key stays");
  await p.evaluate((id) => document.getElementById(id).scrollIntoView(), id);
  await drag(id, 40, 30);
  const moved = await key(id);
  const scale = await player(p, id, (el) => el.view.scale);
  assert.ok(Math.abs(moved.x - before.x - 40 / scale) < 2 / scale && Math.abs(moved.y - before.y - 30 / scale) < 2 / scale, `moved to ${JSON.stringify(moved)} from ${JSON.stringify(before)}`);
  const changes = await events(p, id, "change");
  assert.ok(changes.length >= 1);
  const doc = changes.at(-1).detail.scene;
  assert.equal(doc.format, "inbetween-scene");
  // The event's document is the scene shown: another player loads it to the same keys.
  const other = await add(p, { scene: "scenes/loop.json", paused: "" });
  await player(p, other, (el, doc) => el.load(doc), doc);
  assert.deepEqual(await key(other), moved);
  // Reset: the original again, as a change.
  assert.equal(await player(p, id, (el) => el.shadowRoot.querySelector(".reset").hidden), false);
  assert.equal(await player(p, fixed, (el) => el.shadowRoot.querySelector(".reset").hidden), true);
  await player(p, id, (el) => el.shadowRoot.querySelector(".reset").click());
  assert.deepEqual(await key(id), before);
  assert.equal((await events(p, id, "change")).length, changes.length + 1);
  await shot(p, "player-editable");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("hide: keys, handles, knobs and the timeline each leave the stage or the bar", async () => {
  const p = await course();
  // Tour step 3: a Bézier segment with two handles, keys at (200, 330) and (760, 330).
  const shown = await add(p, { "tour-step": "3", paused: "", overlays: "" });
  const hidden = await add(p, { "tour-step": "3", paused: "", overlays: "", hide: "keys,handles,knobs,timeline" });
  await frames(p);
  const colors = await player(p, shown, (el) => { const css = getComputedStyle(el); return { key: css.getPropertyValue("--key").trim(), handle: css.getPropertyValue("--handle").trim() }; });
  const scene = await player(p, shown, (el) => el.scene);
  const knob = await player(p, shown, (el) => { const k = el.scene.keys[1]; return [k.x + 26 / el.view.scale * Math.cos(k.angle), k.y + 26 / el.view.scale * Math.sin(k.angle)]; });
  const at = { key: [scene.keys[1].x, scene.keys[1].y], handle: scene.handles[0][0], knob };
  assert.ok(near(await pixel(p, shown, ...at.key), colors.key), "a key drawn");
  assert.ok(near(await pixel(p, shown, ...at.handle), colors.handle), "a handle drawn");
  assert.ok(near(await pixel(p, shown, ...at.knob), colors.key), "a knob drawn");
  for (const what of ["key", "handle", "knob"]) {
    const rgba = await pixel(p, hidden, ...at[what]);
    assert.ok(!near(rgba, colors.key) && !near(rgba, colors.handle), `${what} hidden: ${rgba}`);
  }
  assert.equal(await player(p, hidden, (el) => el.shadowRoot.querySelector("[data-control=scrub]").hidden), true);
  assert.equal(await player(p, shown, (el) => el.shadowRoot.querySelector("[data-control=scrub]").hidden), false);
  await player(p, hidden, (el) => el.setAttribute("hide", "keys,labels"));
  assert.equal(await error(p, hidden), "hide: unknown labels; expected some of keys, handles, knobs, timeline");
  await shot(p, "player-hide");
  await p.context().close();
});

test("tour-step: the step's title and text above its scene, with its overlays; a step that is not one is named", async () => {
  const p = await course();
  const { STEPS } = await import("../../www/js/tour.js");
  const id = await add(p, { "tour-step": "4" });
  const shown = await player(p, id, (el) => ({ title: el.shadowRoot.querySelector(".step b").textContent, text: el.shadowRoot.querySelector(".step span").textContent, kind: el.scene.kind, keys: el.scene.keys.length, on: Object.keys(el.overlays.show.on).filter((k) => el.overlays.show.on[k]) }));
  assert.deepEqual(shown, { title: `4. ${STEPS[3].title}`, text: STEPS[3].text, kind: STEPS[3].scene.kind, keys: STEPS[3].scene.keys.length, on: ["polygon", "continuity"] });
  await player(p, id, (el) => el.setAttribute("tour-step", "2"));
  assert.equal(await player(p, id, (el) => el.scene.kind), STEPS[1].scene.kind);
  for (const bad of ["0", "2.5", `${STEPS.length + 1}`, "two"]) {
    await player(p, id, (el, v) => el.setAttribute("tour-step", v), bad);
    assert.match(await error(p, id), /^tour-step: must be (a number|a whole step number) in \[1, \d+\], got "/, bad);
  }
  await shot(p, "player-tour-step");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("theme: light and dark set the colours; auto follows the reader's scheme", async () => {
  const bg = (p, id) => player(p, id, (el) => getComputedStyle(el.shadowRoot.querySelector(".wrap")).backgroundColor);
  const curve = (p, id) => player(p, id, (el) => getComputedStyle(el).getPropertyValue("--curve").trim());
  const light = await course();
  const a = await add(light, { scene: "scenes/loop.json", theme: "dark" });
  const b = await add(light, { scene: "scenes/loop.json", theme: "light" });
  const c = await add(light, { scene: "scenes/loop.json" });
  assert.equal(await bg(light, a), "rgb(20, 24, 33)");
  assert.equal(await bg(light, b), "rgb(255, 255, 255)");
  assert.equal(await curve(light, c), "#2458d6");
  await light.evaluate((id) => document.getElementById(id).scrollIntoView(), a);
  await shot(light, "player-theme-dark");
  await player(light, c, (el) => el.setAttribute("theme", "sepia"));
  assert.equal(await error(light, c), 'theme: must be one of light, dark, auto, got "sepia"');
  const dark = await course({ colorScheme: "dark" });
  const d = await add(dark, { scene: "scenes/loop.json", theme: "auto" });
  const e = await add(dark, { scene: "scenes/loop.json", theme: "light" });
  assert.equal(await curve(dark, d), "#7ea2ff", "auto in a dark scheme");
  assert.equal(await curve(dark, e), "#2458d6", "light stays light");
  await light.context().close();
  await dark.context().close();
});

test("width and height size the player; without them it fills its container's width with a stage of 8:5, and follows it", async () => {
  const p = await course({ width: 700 });
  const sized = await add(p, { scene: "scenes/loop.json", width: "400", height: "300" });
  const fluid = await add(p, { scene: "scenes/loop.json" });
  const box = (id) => player(p, id, (el) => { const r = el.getBoundingClientRect(); return [Math.round(r.width), Math.round(r.height)]; });
  assert.deepEqual(await box(sized), [400, 300]);
  const main = await p.evaluate(() => {
    const m = document.querySelector("main");
    const css = getComputedStyle(m);
    return m.clientWidth - parseFloat(css.paddingLeft) - parseFloat(css.paddingRight);
  });
  const [w] = await box(fluid);
  const stage = await player(p, fluid, (el) => { const r = el.shadowRoot.querySelector("canvas").getBoundingClientRect(); return [r.width, r.height]; });
  assert.ok(Math.abs(w - main) <= 2 && Math.abs(stage[1] - (stage[0] * 5) / 8) <= 2, `${w} in ${main}, stage ${stage}`);
  // Texts above the stage (a tour step, a task) add to the height rather than squeeze it.
  await player(p, fluid, (el) => el.setAttribute("tour-step", "1"));
  const after = await player(p, fluid, (el) => { const r = el.shadowRoot.querySelector("canvas").getBoundingClientRect(); return [r.width, r.height]; });
  assert.ok(Math.abs(after[1] - stage[1]) <= 1, `stage ${stage} → ${after}`);
  assert.ok((await box(fluid))[1] > stage[1] + 40, "the player grew");
  await player(p, fluid, (el) => el.removeAttribute("tour-step"));
  await p.setViewportSize({ width: 420, height: 800 });
  await frames(p);
  const [w2] = await box(fluid);
  assert.ok(w2 < w, "narrower with its container");
  assert.ok(await player(p, fluid, (el) => el.shadowRoot.querySelector("canvas").width > 0));
  await player(p, sized, (el) => el.setAttribute("width", "wide"));
  assert.equal(await error(p, sized), 'width: must be a number in [1, 10000] px, got "wide"');
  await p.context().close();
});

test("embed.html takes every attribute as a query parameter of the same name", async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 800, height: 600 } });
  const p = await ctx.newPage();
  const errors = [];
  p.on("pageerror", (e) => errors.push(String(e)));
  await p.goto(env.url + "embed.html?paused&t=1.25&overlays=polygon&theme=dark&hide=knobs&tour-step=5&controls=play");
  await p.waitForFunction(() => document.getElementById("player").state);
  const r = await p.evaluate(() => {
    const el = document.getElementById("player");
    return { time: el.state.time, playing: el.playing, on: Object.keys(el.overlays.show.on).filter((k) => el.overlays.show.on[k]), theme: el.getAttribute("theme"), hide: el.options.hide, step: el.shadowRoot.querySelector(".step b").textContent, error: el.shadowRoot.querySelector(".error").textContent };
  });
  const { STEPS } = await import("../../www/js/tour.js");
  assert.deepEqual(r, { time: 1.25, playing: false, on: ["polygon"], theme: "dark", hide: ["knobs"], step: `5. ${STEPS[4].title}`, error: "" });
  await shot(p, "embed-options");
  assert.deepEqual(errors, []);
  await ctx.close();
});

test("review 25: play after a single run restarts it; flags other than paused leave playing alone; removing tour-step loads the scene; the author's style, the person's loop and one change per drag", async () => {
  const p = await course();
  // A run of loop once that has ended starts again on play().
  const once = await add(p, { scene: "scenes/loop.json", loop: "once", paused: "" });
  const d = await player(p, once, (el) => el.scene.duration);
  await player(p, once, (el, d) => el.seek(d), d);
  await player(p, once, (el) => el.play());
  await p.waitForTimeout(200);
  const r = await player(p, once, (el) => ({ time: el.time, playing: el.playing }));
  assert.ok(r.playing && r.time > 0 && r.time < 1, JSON.stringify(r));
  // Adding editable (or autoplay) does not restart a paused player.
  await player(p, once, (el) => { el.pause(); el.setAttribute("editable", ""); el.setAttribute("autoplay", ""); });
  assert.equal(await player(p, once, (el) => el.playing), false);
  // The person's scene keeps its own loop: the attribute only plays it so.
  await player(p, once, (el) => el.shadowRoot.querySelector(".reset").click());
  assert.equal((await events(p, once, "change")).at(-1).detail.scene.animation.loop, "repeat");
  // Removing tour-step shows the scene attribute's scene.
  const step = await add(p, { "tour-step": "3", scene: "scenes/wave.json" });
  assert.equal(await player(p, step, (el) => el.scene.keys.length), 2);
  await player(p, step, (el) => el.removeAttribute("tour-step"));
  await p.waitForFunction((id) => document.getElementById(id).scene.keys.length === 5, step);
  // An author's own inline size stays.
  const styled = await p.evaluate(() => {
    const el = document.createElement("inbetween-player");
    el.style.width = "250px";
    el.setAttribute("scene", "scenes/loop.json");
    document.querySelector("main").append(el);
    el.setAttribute("theme", "dark");
    return el.style.width;
  });
  assert.equal(styled, "250px");
  // A scene that cannot be fetched is an error naming the scene.
  const bad = await add(p, { scene: "http://[::1" });
  assert.match(await error(p, bad), /^scene: http:\/\/\[::1/);
  // One change per drag, none for a right-button press, and Escape puts the key back.
  const ed = await add(p, { scene: "scenes/wave.json", paused: "", editable: "" });
  await p.evaluate((id) => document.getElementById(id).scrollIntoView(), ed);
  const at = await player(p, ed, (el) => { const r = el.shadowRoot.querySelector("canvas").getBoundingClientRect(); const [sx, sy] = el.view.toScreen(el.scene.keys[1].x, el.scene.keys[1].y); return [r.left + sx, r.top + sy]; });
  const before = await player(p, ed, (el) => ({ ...el.scene.keys[1] }));
  await p.mouse.move(...at);
  await p.mouse.down({ button: "right" });
  await p.mouse.move(at[0] + 30, at[1] + 30, { steps: 3 });
  await p.mouse.up({ button: "right" });
  assert.deepEqual(await player(p, ed, (el) => ({ ...el.scene.keys[1] })), before, "a right-button drag moves nothing");
  await p.mouse.move(...at);
  await p.mouse.down();
  await p.mouse.move(at[0] + 30, at[1] + 20, { steps: 6 });
  await p.mouse.up();
  assert.equal((await events(p, ed, "change")).length, 1, "one change for one drag");
  await p.mouse.move(at[0] + 30, at[1] + 20);
  await p.mouse.down();
  await p.mouse.move(at[0] + 60, at[1] + 40, { steps: 3 });
  await player(p, ed, (el) => el.focus?.());
  await p.keyboard.press("Escape");
  await p.mouse.up();
  assert.equal((await events(p, ed, "change")).length, 1, "a drag called off is no change");
  // touch-action: none only where keys can be dragged, so a page still scrolls over the rest.
  assert.deepEqual(await p.evaluate(() => [...document.querySelectorAll("inbetween-player")].map((el) => [el.hasAttribute("editable"), getComputedStyle(el.shadowRoot.querySelector("canvas")).touchAction]).map(([e, t]) => e === (t === "none"))).then((v) => v.every(Boolean)), true);
  // The speed control: constant speed solves the constant-speed exercise in the player.
  const ex = await add(p, { scene: "exercises/constant-speed.json", controls: "play,scrub,kind,speed", paused: "" });
  await p.waitForFunction((id) => document.getElementById(id).taskResult, ex);
  assert.equal(await player(p, ex, (el) => el.taskResult.pass), false);
  await player(p, ex, (el) => { const s = el.shadowRoot.querySelector("[data-control=speed]"); s.value = "constant"; s.dispatchEvent(new Event("change")); });
  assert.equal(await player(p, ex, (el) => el.taskResult.pass), true);
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("the attempt link goes to an http(s) page only, never a javascript: URL", async () => {
  const p = await course();
  const id = await add(p, { scene: "exercises/no-overshoot.json", paused: "", embed: "javascript:alert(1)//" });
  await p.waitForFunction((id) => document.getElementById(id).taskResult, id);
  assert.match(await player(p, id, (el) => el.shadowRoot.querySelector(".attempt").href), /^http:\/\/127\.0\.0\.1:\d+\/embed\.html\?editable/);
  await player(p, id, (el) => { el.setAttribute("embed", "https://example.org/mine.html"); el.checkTask(); });
  assert.match(await player(p, id, (el) => el.shadowRoot.querySelector(".attempt").href), /^https:\/\/example\.org\/mine\.html\?editable&controls=/);
  await p.context().close();
});
