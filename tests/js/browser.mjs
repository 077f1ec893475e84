// Headless Chromium (the system's, via playwright-core) against www/ served on loopback.
import { chromium } from "playwright-core";
import { mkdirSync } from "node:fs";
import { serve } from "../../scripts/serve.mjs";

export const SHOTS = new URL("../../test-results/screenshots/", import.meta.url);
mkdirSync(SHOTS, { recursive: true });

const ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];

/** Start the server and the browser; `close()` stops both. */
export async function open() {
  const server = await serve(0);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ARGS,
  });
  return {
    url: server.url,
    browser,
    async close() {
      await browser.close();
      await server.close();
    },
  };
}

/**
 * A new page at `path` whose console errors and page errors are collected in `errors`.
 * Resolves once the page has drawn its first frames.
 */
export async function page(env, path = "", { width = 1280, height = 800, dpr = 1, init, touch = false } = {}) {
  const context = await env.browser.newContext({ viewport: { width, height }, deviceScaleFactor: dpr, hasTouch: touch, isMobile: touch });
  const p = await context.newPage();
  const errors = [];
  p.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  p.on("pageerror", (e) => errors.push(String(e)));
  if (init) await p.addInitScript(init);
  await p.goto(env.url + path);
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  p.errors = errors;
  return p;
}

export function shot(p, name) {
  return p.screenshot({ path: new URL(`${name}.png`, SHOTS).pathname });
}

/** Page coordinates of a world point on the stage. */
export function screen(p, x, y) {
  return p.evaluate(([x, y]) => {
    const { view } = window.inbetween;
    const r = view.canvas.getBoundingClientRect();
    const [sx, sy] = view.toScreen(x, y);
    return [r.left + sx, r.top + sy];
  }, [x, y]);
}

/** The page's scene, as plain data. */
export const scene = (p) => p.evaluate(() => structuredClone(window.inbetween.store.scene));

/** Resolves after the page has drawn `n` more frames. */
export const waitFrames = (p, n = 3) => p.evaluate((n) => new Promise((done) => {
  const f0 = window.inbetween.frames;
  const tick = () => (window.inbetween.frames >= f0 + n ? done() : requestAnimationFrame(tick));
  tick();
}), n);

/** A fresh page with no saved scene. */
export async function freshPage(env, opts) {
  const p = await page(env, "", opts);
  await p.evaluate(() => localStorage.clear());
  await p.reload();
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  return p;
}

/**
 * Drag the middle key of an `n`-key curve across 60 frames: the page's work per frame
 * (milliseconds, sorted), its median and p95.
 */
export async function dragCost(p, n) {
  await p.evaluate((n) => {
    const { store } = window.inbetween;
    const keys = Array.from({ length: n }, (_, i) => ({
      x: 40 + (880 * i) / (n - 1),
      y: 300 + 200 * Math.sin(i * 0.35),
      angle: 0,
      scale: 1,
    }));
    store.commit({ ...store.scene, keys, closed: false, keyTimes: null });
  }, n);
  const k = (await scene(p)).keys[n >> 1];
  const [kx, ky] = await screen(p, k.x, k.y);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.evaluate(() => (window.inbetween.frameMs.length = 0));
  for (let i = 1; i <= 60; i++) {
    await p.mouse.move(kx + i * 1.5, ky + Math.sin(i / 5) * 20);
    await waitFrames(p, 1);
  }
  await p.mouse.up();
  const ms = await p.evaluate(() => [...window.inbetween.frameMs].sort((a, b) => a - b));
  return { ms, median: ms[ms.length >> 1], p95: ms[Math.floor(ms.length * 0.95)], frames: ms.length };
}

/**
 * Drag a key of the graph editor's active track across 60 frames, with `tracks` tracks of
 * `keys` keys each in the scene (the timing, the rotation, the scale and other channels):
 * the page's work per frame (milliseconds, sorted), its median and p95.
 */
export async function graphDragCost(p, tracks = 5, keys = 200) {
  await p.evaluate(([tracks, keys]) => {
    const { store, graph } = window.inbetween;
    const d = store.scene.duration;
    const track = (f) => ({ keys: Array.from({ length: keys }, (_, i) => ({ time: (d * i) / (keys - 1), value: f(i / (keys - 1)) })) });
    const names = ["timing", "rotation", "scale", "opacity", "wobble", "extra1", "extra2"].slice(0, tracks);
    const shapes = { timing: (u) => u, rotation: (u) => Math.sin(12 * u), scale: (u) => 1 + 0.3 * Math.sin(20 * u) };
    const all = Object.fromEntries(names.map((n) => [n, track(shapes[n] ?? ((u) => 0.5 + 0.4 * Math.cos(15 * u)))]));
    store.commit({ ...store.scene, tracks: all });
    store.playing = false;
    graph.activate("scale");
  }, [tracks, keys]);
  await p.locator("#graph").scrollIntoViewIfNeeded();
  await waitFrames(p, 2);
  const [kx, ky] = await p.evaluate((i) => {
    const { graph } = window.inbetween;
    const r = graph.els.canvas.getBoundingClientRect();
    const k = graph.points().keys[i];
    return [r.left + k.x, r.top + k.y];
  }, keys >> 1);
  await p.mouse.move(kx, ky);
  await p.mouse.down();
  await p.evaluate(() => (window.inbetween.frameMs.length = 0));
  for (let i = 1; i <= 60; i++) {
    await p.mouse.move(kx + Math.sin(i / 7) * 2, ky + Math.sin(i / 5) * 20);
    await waitFrames(p, 1);
  }
  await p.mouse.up();
  const ms = await p.evaluate(() => [...window.inbetween.frameMs].sort((a, b) => a - b));
  return { ms, median: ms[ms.length >> 1], p95: ms[Math.floor(ms.length * 0.95)], frames: ms.length };
}
