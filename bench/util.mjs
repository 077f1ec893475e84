// Shared helpers of the Node benchmarks.
import { readFileSync } from "node:fs";
import * as core from "../www/pkg/inbetween.js";

core.initSync({ module: readFileSync(new URL("../www/pkg/inbetween_bg.wasm", import.meta.url)) });
export { core };

/** Median milliseconds of `runs` calls of `f` after `warmup` calls. */
export function median(f, runs = 15, warmup = 3) {
  for (let i = 0; i < warmup; i++) f();
  const t = [];
  for (let i = 0; i < runs; i++) {
    const start = process.hrtime.bigint();
    f();
    t.push(Number(process.hrtime.bigint() - start) / 1e6);
  }
  t.sort((a, b) => a - b);
  return t[runs >> 1];
}

/** `n` keys on a wobbly path, deterministic, as the native benchmark makes them. */
export function keys(n) {
  return Array.from({ length: n }, (_, i) => {
    const a = i * 0.7;
    return [i * 10 + 30 * Math.sin(a), 200 * Math.cos(a * 0.31) + 20 * Math.sin(a * 3)];
  });
}
