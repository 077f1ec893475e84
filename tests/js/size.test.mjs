// The download: www/pkg's .wasm plus its JS glue (the module and its snippets), gzipped at
// level 9 as a static server would send them. The README states the figure.
//
// GOAL is issue 9's target (GSAP with MotionPathPlugin and CustomEase weigh 41.8 KB
// gzipped). It is not met yet; BUDGET is the size measured now with a little room, so that
// nothing grows the download unnoticed while the work towards GOAL goes on (issue 18: a
// player build and the exports loaded on demand). 89.5 KB after the checked JS boundary and
// the exact nearest point; 118.8 KB with Track in the binding (its code is 40 KB of wasm
// before gzip: the track 29, its spec reader 11); 130.3 KB with springs, tracks in an
// Animation, motionContinuity and matchVelocity (the spec readers' messages are much of it);
// 132.5 KB after the layout of issue 19; 138.2 KB with the CSS and Web Animations exports
// of Track and Animation (issue 16: 5.7 KB over the 133 KB budget, most of it the keyframe
// writers and their strings; not yet trimmed, see the css branch's report); 141.5 KB with
// the glTF scale track sampler beside them; 143.0 KB with a scalar track's packed sampling
// and sampleView (issue 16's speed); 150.6 KB with Animation.toTracks (its fitting, the
// clone of an animation: 5 KB) and Curve.segmentBasis (issue 17's T·M·G); 151.0 KB after the
// review fixes (orientation at vanishing speed, unwrapped CSS angles); 152.6 KB with
// Animation.trackData (a track written back as data, the timing made of the motion with its
// refinement between joints: issue 17's graph editor); 154.1 KB after issue 15's last fixes
// (glTF's float32 checks, a track's resolution, the view arena's cap); 162.0 KB with
// checkTask (issue 20's exercises: the task reader and its conditions, 7.9 KB, most of it
// the reader's messages). Issue 18 is where this comes back down.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { gzipSync } from "node:zlib";

const GOAL = 40 * 1024;
const BUDGET = 163 * 1024;

const pkg = new URL("../../www/pkg/", import.meta.url);
const files = readdirSync(pkg, { recursive: true })
  .map(String)
  .filter((f) => f.endsWith(".wasm") || (f.endsWith(".js") && !f.endsWith(".d.ts")));

export function gzipped(file) {
  return gzipSync(readFileSync(new URL(file, pkg)), { level: 9 }).length;
}

test("the wasm and its JS glue stay within the size budget", () => {
  assert.ok(files.includes("inbetween_bg.wasm") && files.includes("inbetween.js"), `${files}`);
  assert.ok(files.some((f) => f.startsWith("snippets")), "the inline JS snippets are counted");
  const sizes = Object.fromEntries(files.map((f) => [f, gzipped(f)]));
  const total = Object.values(sizes).reduce((a, b) => a + b, 0);
  const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
  console.log(`download: ${kb(total)} gzipped (${Object.entries(sizes).map(([f, n]) => `${f} ${kb(n)}`).join(", ")}); goal ${kb(GOAL)}`);
  assert.ok(total <= BUDGET, `${kb(total)} gzipped exceeds the budget of ${kb(BUDGET)}`);
});
