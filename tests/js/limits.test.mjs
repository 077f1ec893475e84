// Every bulk call of the JS API at its limit (bench/limits.mjs: a spec of 1,000,000 points,
// 2^22 samples, a track of 2^17 keys, …), each in a process of its own: it answers (no trap,
// no error), and grows wasm memory by no more than the bound the README's Limits table
// states. Times are measured by `node bench/limits.mjs`, not asserted here.
import { test } from "node:test";
import assert from "node:assert/strict";
import { CASES, run, mib } from "../../bench/limits.mjs";

test(`each of the ${CASES.length} bulk calls at its limit answers within its memory bound`, { timeout: 20 * 60 * 1000 }, () => {
  const failures = [];
  for (const [name, limit, , , bound] of CASES) {
    const r = run(name, 1);
    if (r.error) failures.push(`${name} (${limit}): ${r.error}`);
    else if (r.grew > bound) failures.push(`${name} (${limit}): grew wasm memory by ${mib(r.grew)}, bound ${mib(bound)}`);
  }
  assert.deepEqual(failures, []);
});
