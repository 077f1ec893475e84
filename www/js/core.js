// The wasm core, loaded once per page and shared by every module that needs it.
import init, * as core from "../pkg/inbetween.js";

let ready = null;

/** Resolves to the module's exports (Curve, Animation, blend, …) once wasm is instantiated. */
export function loadCore() {
  ready ??= init({ module_or_path: new URL("../pkg/inbetween_bg.wasm", import.meta.url) }).then(() => core);
  return ready;
}
