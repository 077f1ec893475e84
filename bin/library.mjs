// The library for the command-line tools, in Node: the built package (./scripts/build.sh),
// its wasm read from disk. (In the npm package this file is the package's node.js entry.)
import { readFileSync } from "node:fs";
import { initSync } from "../www/pkg/inbetween.js";

initSync({ module: readFileSync(new URL("../www/pkg/inbetween_bg.wasm", import.meta.url)) });
export * from "../www/pkg/inbetween.js";
