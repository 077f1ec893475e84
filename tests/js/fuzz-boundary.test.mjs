// The fuzz of the JS boundary (fuzz-boundary.mjs): a seeded sample in the normal test run,
// in Node and a slice in headless Chromium. The long run is one command:
//
//   FUZZ_CASES=1000000 FUZZ_SEED=$RANDOM node --test tests/js/fuzz-boundary.test.mjs
//
// (FUZZ_BROWSER_CASES sets the Chromium slice; 0 skips it.)
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import core, { wasm } from "./core.mjs";
import { fuzz } from "./fuzz-boundary.mjs";
import { open } from "./browser.mjs";

const CASES = Number(process.env.FUZZ_CASES ?? 6000);
const SEED = Number(process.env.FUZZ_SEED ?? 20261216);
const BROWSER_CASES = Number(process.env.FUZZ_BROWSER_CASES ?? 1500);
/** Growth allowed after the warm-up: none, but for a page or two of allocator slack. */
const SLACK = 2 * 65536;

function report(where, r) {
  const mb = (n) => `${(n / 2 ** 20).toFixed(1)} MiB`;
  console.log(`${where}: ${r.cases} cases (seed ${SEED}), ${r.errors} named errors, ${r.answers} answers (${r.checked} against a computation in JS), ${r.getters} hostile getters run, ${r.targets.length} exports and members; wasm memory ${mb(r.memory.before)} → ${mb(r.memory.warm)} after the warm-up → ${mb(r.memory.after)}`);
}

function check(r, cases) {
  assert.deepEqual(r.failures, []);
  assert.equal(r.cases, cases);
  assert.ok(r.memory.after - r.memory.warm <= SLACK, `wasm memory grew after the warm-up: ${r.memory.warm} → ${r.memory.after}`);
  // Every export and member was called.
  for (const t of r.targets) assert.ok(r.calls[t] > 0 || cases < 20 * r.targets.length, `${t} was never called`);
}

test(`fuzz: ${CASES} random JS values into every export and member, in Node`, () => {
  const r = fuzz({ core, wasmMemory: wasm.memory, cases: CASES, seed: SEED });
  report("Node", r);
  assert.ok(r.targets.includes("Curve.pointsAtDistances") && r.targets.includes("new Animation") && r.targets.includes("sampleEase"));
  check(r, CASES);
});

test(`fuzz: ${BROWSER_CASES} cases in headless Chromium`, { skip: BROWSER_CASES === 0 }, async () => {
  const env = await open();
  try {
    const page = await env.browser.newPage();
    const source = readFileSync(new URL("./fuzz-boundary.mjs", import.meta.url), "utf8");
    // A page of its own, on the server's origin, without the playground's CSP.
    await page.route("**/__fuzz/**", (route) => {
      const html = route.request().url().endsWith(".html");
      route.fulfill({ contentType: html ? "text/html" : "text/javascript", body: html ? "<!doctype html><title>fuzz</title>" : source });
    });
    await page.goto(`${env.url}__fuzz/index.html`);
    const r = await page.evaluate(async ({ cases, seed }) => {
      const core = await import("/pkg/inbetween.js");
      const wasm = await core.default();
      const { fuzz } = await import("/__fuzz/fuzz-boundary.mjs");
      return fuzz({ core, wasmMemory: wasm.memory, cases, seed });
    }, { cases: BROWSER_CASES, seed: SEED });
    report("Chromium", r);
    check(r, BROWSER_CASES);
  } finally {
    await env.close();
  }
});
