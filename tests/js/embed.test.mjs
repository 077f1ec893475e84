// End-to-end: <inbetween-player> in a course page, and embed.html for iframes.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, shot } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

async function load(path) {
  const ctx = await env.browser.newContext({ viewport: { width: 1000, height: 1300 } });
  const p = await ctx.newPage();
  p.errors = [];
  p.on("console", (m) => m.type() === "error" && p.errors.push(m.text()));
  p.on("pageerror", (e) => p.errors.push(String(e)));
  await p.goto(env.url + path);
  return p;
}

const state = (p, id) => p.evaluate((id) => document.getElementById(id).state, id);
const visible = (p, id) => p.evaluate((id) => {
  const root = document.getElementById(id).shadowRoot;
  return [...root.querySelectorAll("[data-control]")].filter((e) => !e.hidden).map((e) => e.dataset.control);
}, id);

test("two players on one page run independently on one wasm module", async () => {
  const p = await load("players.html");
  await p.waitForFunction(() => ["a", "b"].every((id) => document.getElementById(id).state));
  assert.deepEqual(await visible(p, "a"), ["play", "scrub"]);
  assert.deepEqual(await visible(p, "b"), ["play", "scrub", "kind"]);
  // Pause one: it stops, the other goes on.
  await p.evaluate(() => document.getElementById("a").shadowRoot.querySelector("[data-control=play]").click());
  const a0 = await state(p, "a"), b0 = await state(p, "b");
  await p.waitForTimeout(300);
  const a1 = await state(p, "a"), b1 = await state(p, "b");
  assert.equal(a1.time, a0.time, "a is paused");
  assert.ok(b1.time > b0.time && Math.hypot(b1.x - b0.x, b1.y - b0.y) > 0.1, "b moves");
  // Attributes change at run time.
  await p.evaluate(() => document.getElementById("b").setAttribute("controls", "play"));
  assert.deepEqual(await visible(p, "b"), ["play"]);
  await p.evaluate(() => document.getElementById("a").setAttribute("scene", "scenes/wave.json"));
  await p.waitForFunction(() => document.getElementById("a").scene?.kind === "natural");
  // One wasm module for the page.
  const fetched = await p.evaluate(() => performance.getEntriesByType("resource").filter((r) => r.name.endsWith(".wasm")).length);
  assert.equal(fetched, 1);
  // The kind control switches the kind and keeps the keys.
  const keys = await p.evaluate(() => document.getElementById("b").scene.keys.length);
  await p.evaluate(() => {
    const s = document.getElementById("b").shadowRoot.querySelector("[data-control=kind]");
    s.value = "bspline";
    s.dispatchEvent(new Event("change"));
  });
  assert.equal(await p.evaluate(() => document.getElementById("b").scene.kind), "bspline");
  assert.equal(await p.evaluate(() => document.getElementById("b").scene.keys.length), keys);
  await shot(p, "players");
  assert.deepEqual(p.errors, []);
  await p.context().close();
});

test("a player validates its attributes and shows errors as text", async () => {
  const p = await load("players.html");
  await p.waitForFunction(() => document.getElementById("a").state);
  await p.evaluate(() => document.getElementById("a").setAttribute("controls", "play,<b>x</b>"));
  const err = await p.evaluate(() => document.getElementById("a").shadowRoot.querySelector(".error").textContent);
  assert.match(err, /^controls: unknown <b>x<\/b>; expected some of play, scrub, kind, speed$/);
  assert.equal(await p.evaluate(() => document.getElementById("a").shadowRoot.querySelectorAll(".error *").length), 0);
  await p.evaluate(() => document.getElementById("b").setAttribute("scene", "scenes/missing.json"));
  await p.waitForFunction(() => !document.getElementById("b").shadowRoot.querySelector(".error").hidden);
  assert.match(await p.evaluate(() => document.getElementById("b").shadowRoot.querySelector(".error").textContent), /missing\.json answered 404/);
  await p.context().close();
});

test("embed.html shows the scene of its hash with the controls of its query", async () => {
  const main = await load("");
  await main.waitForFunction(() => window.inbetween?.frames > 2);
  await main.evaluate(() => window.inbetween.store.commit({ ...window.inbetween.store.scene, kind: "natural" }));
  await main.click("#share");
  const url = await main.inputValue("#share-url");
  const hash = url.slice(url.indexOf("#"));
  const p = await load(`embed.html?controls=play,kind${hash}`);
  await p.waitForFunction(() => document.getElementById("player").state);
  assert.equal(await p.evaluate(() => document.getElementById("player").scene.kind), "natural");
  assert.deepEqual(await visible(p, "player"), ["play", "kind"]);
  const size = await p.evaluate(() => {
    const c = document.getElementById("player").shadowRoot.querySelector("canvas");
    return [c.clientWidth, window.innerWidth];
  });
  assert.equal(size[0], size[1], "sized to its container");
  await shot(p, "embed");
  assert.deepEqual(p.errors, []);
  assert.deepEqual(main.errors, []);
  await p.context().close();
  await main.context().close();
});
