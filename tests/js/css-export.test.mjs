// The CSS and Web Animations exports of Track and Animation, in Node: their shapes and
// their errors. tests/js/css-browser.test.mjs plays them in Chromium.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";

const { Track, Animation } = core;

test("Track.toWebAnimation: one keyframe per key, options for element.animate", () => {
  const t = new Track({ keys: [
    { time: 1, value: 0, interpolation: "hold" },
    { time: 2, value: 1, interpolation: "linear" },
    { time: 3, value: 0.5 },
    { time: 5, value: 1 },
  ], after: "mirror" });
  const { keyframes, options } = t.toWebAnimation("opacity");
  assert.deepEqual(keyframes.map((k) => k.offset), [0, 0.25, 0.5, 1]);
  assert.deepEqual(keyframes.map((k) => k.opacity), [0, 1, 0.5, 1]);
  assert.deepEqual(keyframes.slice(0, 2).map((k) => k.easing), ["steps(1, end)", "linear"]);
  assert.match(keyframes[2].easing, /^cubic-bezier\(0\.333333333333333\d*, 0, 0\.666666666666666\d*, 1\)$/);
  assert.deepEqual(Object.keys(keyframes[0]), ["offset", "opacity", "easing"]);
  assert.deepEqual(options, { duration: 4000, delay: 1000, fill: "both", iterations: Infinity, direction: "alternate" });
  // Hyphenated properties in camel case, custom properties as they are.
  assert.ok("zIndex" in t.toWebAnimation("z-index").keyframes[0]);
  assert.ok("--x" in t.toWebAnimation("--x").keyframes[0]);
  const css = t.toCssKeyframes("fade", "opacity");
  assert.match(css, /^\/\* animation: fade 4s linear 1s infinite alternate both; \*\/\n@keyframes fade \{\n  0% \{ opacity: 0; animation-timing-function: steps\(1, end\); \}\n  25% \{ opacity: 1;/);
  assert.match(css, /\n  100% \{ opacity: 1; animation-timing-function: linear; \}\n\}\n$/);
});

test("Track exports: hostile arguments and tracks CSS cannot play are Errors naming them", () => {
  const t = new Track({ keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }] });
  const thrown = (f) => { try { f(); } catch (e) { assert.ok(e instanceof Error); return e.message; } assert.fail("no error"); };
  for (const bad of ["", "Opacity", "-x", "--", "a b", "opacity; color: red", "x}", "offset", "easing", "composite", "x".repeat(101)]) {
    assert.match(thrown(() => t.toWebAnimation(bad)), /^property: must/, bad);
    assert.match(thrown(() => t.toCssKeyframes("fade", bad)), /^property: must/, bad);
  }
  for (const bad of [undefined, null, 1, ["opacity"], { toString: () => "opacity" }, new String("opacity")]) {
    assert.match(thrown(() => t.toWebAnimation(bad)), /^property: must be a string, got /);
  }
  assert.match(thrown(() => t.toCssKeyframes("</style>", "opacity")), /^name: must be a CSS name/);
  assert.match(thrown(() => t.toCssKeyframes(5, "opacity")), /^name: must be a string/);
  assert.match(thrown(() => t.toCssKeyframes("fade")), /^property: must be a string, got undefined/);
  const v = new Track({ keys: [{ time: 0, value: [0, 0] }, { time: 1, value: [1, 2] }] });
  assert.match(thrown(() => v.toWebAnimation("scale")), /^this: must be a track of numbers/);
  const lin = new Track({ keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }], after: "linear" });
  assert.match(thrown(() => lin.toWebAnimation("opacity")), /^after: must be constant, cycle or mirror/);
  const freed = new Track({ keys: [{ time: 0, value: 0 }] });
  freed.free();
  assert.match(thrown(() => freed.toWebAnimation("opacity")), /^this: must be a Track/);
});

test("Animation.toWebAnimation: transform keyframes, and channel keyframes of their own, in order", () => {
  const a = new Animation({
    path: { kind: "catmull-rom", points: [[0, 0], [100, 60], [200, 0]] }, duration: 2, loop: "repeat",
    channels: {
      opacity: { keys: [{ time: 0, value: 0 }, { time: 0.5, value: 1, interpolation: "hold" }, { time: 2, value: 0.5 }] },
      tint: [0, 1, 0],
      "not css": { keys: [{ time: 0, value: 1 }] },
    },
  });
  const { keyframes, options } = a.toWebAnimation();
  assert.deepEqual(options, { duration: 2000, delay: 0, fill: "both", iterations: Infinity, direction: "normal" });
  const offsets = keyframes.map((k) => k.offset);
  assert.deepEqual(offsets, [...offsets].sort((x, y) => x - y), "in order of offset");
  const moves = keyframes.filter((k) => "transform" in k);
  assert.ok(moves.length > 10 && moves.every((k) => k.easing === "linear" && /^translate\(.*px, .*px\) rotate\(.*rad\)$/.test(k.transform)));
  const fades = keyframes.filter((k) => "opacity" in k);
  assert.deepEqual(fades.map((k) => [k.offset, k.opacity]), [[0, 0], [0.25, 1], [1, 0.5]]);
  assert.equal(fades[1].easing, "steps(1, end)");
  assert.ok(keyframes.every((k) => Object.keys(k).length === 3), "each keyframe one property");
  const css = a.toCssKeyframes("glide");
  assert.match(css, /^\/\* animation: glide 2s linear infinite, glide-opacity 2s linear infinite; \*\/\n@keyframes glide \{/);
  assert.match(css, /\n@keyframes glide-opacity \{\n  0% \{ opacity: 0; animation-timing-function: cubic-bezier\(/);
});
