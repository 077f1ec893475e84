// The attributes of <inbetween-player> (and the query parameters of embed.html, the same
// names): each read from its text into a value, or an error that names the attribute and
// the rule. Plain functions of strings, so the element and the iframe form read them alike.
import { OVERLAYS } from "./overlays.js";
import { STEPS } from "./tour.js";

export const CONTROLS = ["play", "scrub", "kind", "speed"];
export const HIDE = ["keys", "handles", "knobs", "timeline"];
export const LOOPS = ["once", "repeat", "pingpong"];
export const THEMES = ["light", "dark", "auto"];
/** "curvature" names the overlay of tangent, acceleration and curvature (the playground's "frenet"). */
const OVERLAY_ALIASES = { curvature: "frenet" };

/** Every attribute the element reads, as `observedAttributes`. */
export const ATTRIBUTES = ["scene", "controls", "overlays", "autoplay", "paused", "loop", "t", "editable", "hide", "tour-step", "theme", "width", "height", "fill"];

/** `raw`, a comma-separated list of names out of `allowed`: `{ value, error }`. */
function list(name, raw, allowed, aliases = {}) {
  const names = raw.split(",").map((s) => s.trim()).filter(Boolean).map((s) => aliases[s] ?? s);
  const unknown = names.filter((n) => !allowed.includes(n));
  const error = unknown.length ? `${name}: unknown ${unknown.join(", ")}; expected some of ${[...allowed, ...Object.keys(aliases)].join(", ")}` : null;
  return { value: names.filter((n) => allowed.includes(n)), error };
}

/** `raw`, one name out of `allowed` (or absent: `fallback`). */
function one(name, raw, allowed, fallback) {
  if (raw === null) return { value: fallback, error: null };
  const v = raw.trim();
  return allowed.includes(v) ? { value: v, error: null } : { value: fallback, error: `${name}: must be one of ${allowed.join(", ")}, got "${raw}"` };
}

/** `raw`, a plain decimal number in [lo, hi] (or absent: null). */
function number(name, raw, lo, hi, unit = "") {
  if (raw === null) return { value: null, error: null };
  const v = /^\s*[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\s*$/i.test(raw) ? Number(raw) : NaN;
  return v >= lo && v <= hi ? { value: v, error: null } : { value: null, error: `${name}: must be a number in [${lo}, ${hi}]${unit}, got "${raw}"` };
}

/**
 * The options that `get(name)` (an attribute's text, or null when absent) gives:
 * `{ controls, overlays, playing, loop, t, editable, hide, step, theme, width, height }`,
 * and `errors`, each attribute's message or null.
 */
export function readOptions(get) {
  const has = (name) => get(name) !== null;
  const read = {
    controls: list("controls", get("controls") ?? "play,scrub", CONTROLS),
    overlays: list("overlays", get("overlays") ?? "", OVERLAYS, OVERLAY_ALIASES),
    hide: list("hide", get("hide") ?? "", HIDE),
    loop: one("loop", get("loop"), LOOPS, null),
    theme: one("theme", get("theme"), THEMES, "auto"),
    t: number("t", get("t"), 0, 1e9, " s"),
    step: number("tour-step", get("tour-step"), 1, STEPS.length),
    width: number("width", get("width"), 1, 10000, " px"),
    height: number("height", get("height"), 1, 10000, " px"),
  };
  if (read.step.value !== null && !Number.isInteger(read.step.value)) read.step = { value: null, error: `tour-step: must be a whole step number in [1, ${STEPS.length}], got "${get("tour-step")}"` };
  const options = Object.fromEntries(Object.entries(read).map(([k, r]) => [k, r.value]));
  const errors = Object.fromEntries(Object.entries(read).map(([k, r]) => [k, r.error]));
  // Playing unless `paused` (autoplay is the default, and says so).
  options.playing = !has("paused");
  options.editable = has("editable");
  return { ...options, errors };
}
