// Load the built wasm package in Node, as a course page's build step or a test would.
import { readFileSync } from "node:fs";
import * as core from "../../www/pkg/inbetween.js";

/** The instance's exports (its `memory` among them). */
export const wasm = core.initSync({ module: readFileSync(new URL("../../www/pkg/inbetween_bg.wasm", import.meta.url)) });

export default core;
