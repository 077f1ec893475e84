// The README's JS snippets run as written (after their import lines, which name the same
// exports this test passes in).
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import core from "./core.mjs";

const readme = readFileSync(new URL("../../README.md", import.meta.url), "utf8");
const blocks = [...readme.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);

test(`the README's ${blocks.length} JS snippets run`, async () => {
  assert.ok(blocks.length >= 2);
  const AsyncFunction = (async () => {}).constructor;
  for (const code of blocks) {
    const body = code
      .split("\n")
      .filter((l) => !/^\s*import\b/.test(l) && !/^\s*await init\(\);/.test(l))
      .join("\n");
    const names = Object.keys(core).filter((k) => /^[A-Za-z_$][\w$]*$/.test(k) && k !== "default");
    const run = new AsyncFunction(...names, body);
    await run(...names.map((k) => core[k]));
  }
});
