// Node benchmark of the interpolation core through the wasm package:
// `node bench/core.mjs` after ./scripts/build.sh.
import { core, median, keys } from "./util.mjs";

const c = new core.Curve({ kind: "catmull-rom", points: keys(100) });
let sink = 0;
const ms = median(() => (sink += c.sample(1_000_000)[7]));
console.log(`sample: 1,000,000 points of a 100-key catmull-rom: ${ms.toFixed(2)} ms, ${(1e3 / ms).toFixed(0)} M points/s`);

let last = 0;
for (const n of [1_000, 10_000, 100_000]) {
  const spec = { kind: "natural", points: keys(n) };
  const t = median(() => new core.Curve(spec).free(), 9, 2);
  console.log(`natural build, ${String(n).padStart(7)} keys: ${t.toFixed(3)} ms${last ? `, ${(t / last).toFixed(1)}× the previous` : ""}`);
  last = t;
}
if (Number.isNaN(sink)) console.log(sink);
