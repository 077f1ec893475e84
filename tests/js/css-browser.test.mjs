// Issue 16's test of the CSS export: in headless Chromium, a Track's keyframes played by
// Chromium itself (Web Animations, and CSS @keyframes) read back through getComputedStyle
// and compared with track.valueAt(t).
//
// Measured here (Chromium 156, the system's): the stretches Chromium plays exactly (hold,
// linear, cubic-bezier()) read back within 5.08e-7 of valueAt, in both forms. That is the
// precision of the reading more than of the keyframes: Chromium keeps opacity as a float
// (6e-8) and serializes computed numbers to 6 significant digits (up to 5e-7 near 1), which
// hides its cubic-bezier solve's own error (it iterates to |x(s) − p| < 1e-7, by its
// source; not separated here). EXACT, 1e-6, is that bound with room; an eased stretch
// written as linear() is within CSS_TOLERANCE (0.005) of its value change, plus EXACT.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open } from "./browser.mjs";

const EXACT = 1e-6;

let env, page;
before(async () => {
  env = await open();
  page = await (await env.browser.newContext()).newPage();
  // A page of the same origin without the playground's CSP: inline <style> is allowed.
  await page.goto(env.url + "css-export-blank");
  await page.evaluate(async () => {
    const m = await import("/pkg/inbetween.js");
    await m.default();
    window.m = m;
  });
});
after(() => env?.close());

// Opacity within [0, 1] everywhere (auto-clamped keys never overshoot; the free handles
// stay inside), every kind of stretch: Bézier found and free, equal values split, hold,
// linear, an ease exact as cubic-bezier and one as linear().
const SPEC = {
  keys: [
    { time: 0.5, value: 0.1 },
    { time: 1, value: 0.9, handles: "free", in: [-0.2, -0.1], out: [0.1, 0.05] },
    { time: 1.4, value: 0.9, handles: "free", in: [-0.1, -0.2], out: [0.3, 0.05] },
    { time: 1.8, value: 0.3, interpolation: "hold" },
    { time: 2.1, value: 0.6, interpolation: "linear" },
    { time: 2.5, value: 0.2, interpolation: "quad-out" },
    { time: 2.9, value: 0.8, interpolation: "sine-in-out" },
    { time: 3.3, value: 0.4 },
  ],
};
// Times on whole microseconds (Chromium keeps times as integers of them), 20 across the
// keys and 40 more between, plus before and after.
const TIMES = [0, 0.25, ...Array.from({ length: 61 }, (_, k) => 0.5 + (2.8 * k) / 60), 3.5, 4].map(
  (t) => Math.round(t * 1e6) / 1e6,
);
/** The tolerance at time t: EXACT, or the linear() form's. */
const tolerance = (t) => (t > 2.9 && t < 3.3 ? 0.005 * 0.4 + EXACT : EXACT);

test("Track.toWebAnimation played by Chromium matches valueAt", async () => {
  const rows = await page.evaluate(({ spec, times }) => {
    const track = new m.Track(spec);
    const { keyframes, options } = track.toWebAnimation("opacity");
    const el = document.body.appendChild(document.createElement("div"));
    const anim = el.animate(keyframes, options);
    anim.pause();
    return times.map((t) => {
      anim.currentTime = t * 1000;
      return [t, Number(getComputedStyle(el).opacity), track.valueAt(t)];
    });
  }, { spec: SPEC, times: TIMES });
  let worst = 0;
  for (const [t, got, want] of rows) {
    const d = Math.abs(got - want);
    if (tolerance(t) === EXACT) worst = Math.max(worst, d);
    assert.ok(d <= tolerance(t), `at ${t}: Chromium ${got}, valueAt ${want} (${d})`);
  }
  console.log(`Web Animations: exact stretches within ${worst.toExponential(2)}`);
});

test("Track.toCssKeyframes played by Chromium matches valueAt (negative delay, paused)", async () => {
  const rows = await page.evaluate(({ spec, times }) => {
    const track = new m.Track(spec);
    const css = track.toCssKeyframes("fade", "opacity");
    const decl = css.match(/^\/\* animation: (.*); \*\//)[1];
    const style = document.head.appendChild(document.createElement("style"));
    style.textContent = css;
    const [name, duration] = decl.split(" ");
    return times.map((t) => {
      const el = document.body.appendChild(document.createElement("div"));
      // The shorthand's delay is the first key's time: play from t by a delay of −(t − start).
      el.style.animation = `${name} ${duration} linear ${-(t - track.start)}s 1 both paused`;
      const got = Number(getComputedStyle(el).opacity);
      el.remove();
      return [t, got, track.valueAt(t)];
    });
  }, { spec: SPEC, times: TIMES.filter((t) => t >= 0.5) });
  let worst = 0;
  for (const [t, got, want] of rows) {
    const d = Math.abs(got - want);
    if (tolerance(t) === EXACT) worst = Math.max(worst, d);
    assert.ok(d <= tolerance(t), `at ${t}: Chromium ${got}, valueAt ${want} (${d})`);
  }
  console.log(`CSS @keyframes: exact stretches within ${worst.toExponential(2)}`);
});

test("Animation.toWebAnimation: the path's transform and an opacity channel", async () => {
  const rows = await page.evaluate(() => {
    const a = new m.Animation({
      path: { kind: "linear", points: [[0, 0], [100, 0]] }, duration: 2, loop: "pingpong",
      channels: { opacity: { keys: [{ time: 0.4, value: 0 }, { time: 1.6, value: 1 }] } },
    });
    const { keyframes, options } = a.toWebAnimation();
    const el = document.body.appendChild(document.createElement("div"));
    const anim = el.animate(keyframes, options);
    anim.pause();
    return [0.1, 0.5, 0.9, 1.3, 1.9, 2.5, 3.7].map((t) => {
      anim.currentTime = t * 1000;
      const s = getComputedStyle(el);
      return [t, Number(s.opacity), new DOMMatrix(s.transform).m41, a.channelsAt(t).opacity, a.positionAt(t)[0]];
    });
  });
  for (const [t, opacity, x, wantOpacity, wantX] of rows) {
    assert.ok(Math.abs(opacity - wantOpacity) <= EXACT, `opacity at ${t}: ${opacity} vs ${wantOpacity}`);
    assert.ok(Math.abs(x - wantX) <= 0.005 * 100, `x at ${t}: ${x} vs ${wantX}`);
  }
});
