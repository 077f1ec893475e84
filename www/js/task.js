// Exercises: a scene's `task`, its conditions as a person reads them, and the core's check
// of them (checkTask) with the numbers it measured. The measuring is the core's; this file
// only words it.
import { animationSpec } from "./scene.js";

const num = (x, digits = 3) => (Number.isInteger(x) ? String(x) : Number(x.toPrecision(digits)).toString());
const s = (t) => `${num(t)} s`;

/** A condition as a sentence. */
export function describe(c) {
  if (c.passes) return `passes (${c.passes.map((x) => num(x)).join(", ")}) between ${s(c.between[0])} and ${s(c.between[1])}, within ${num(c.within)}`;
  if (c.arrives) return `arrives at the end with speed at most ${num(c.within ?? 1e-6)}`;
  if (c.overshoot) return c.within ? `no stretch overshoots by more than ${num(c.within)}` : "no stretch overshoots its keys";
  if (c.continuity) return `${c.continuity} in time at every key`;
  if (c.inside) {
    const h = c.inside.length / 2;
    return `stays inside (${c.inside.slice(0, h).map((x) => num(x)).join(", ")}) – (${c.inside.slice(h).map((x) => num(x)).join(", ")})`;
  }
  if (c.length) return c.length[0] > 0 ? `path length between ${num(c.length[0])} and ${num(c.length[1])}` : `path length at most ${num(c.length[1])}`;
  if (c.speed) return `constant speed, within ${num(100 * c.within)} %`;
  return "a condition";
}

/** What was measured for condition `c`, as a phrase. */
export function measured(c, r) {
  const m = num(r.measured, 4);
  if (c.passes) return `closest ${m} at ${s(r.time)}`;
  if (c.arrives) return `speed ${m} at the end`;
  if (c.overshoot) return r.measured > 0 ? `overshoots by ${m}` : "no overshoot";
  if (c.continuity) return r.pass || r.time === undefined ? `${r.class} or better at every key` : `${r.class} at ${s(r.time)}`;
  if (c.inside) return r.measured > 0 ? `leaves it by ${m}` : "inside";
  if (c.length) return `length ${m}`;
  if (c.speed) return `speed varies by ${num(100 * r.measured, 3)} %`;
  return m;
}

/** The core's check of `scene`'s task: `{ pass, results }` (throws naming a bad field). Only
 *  the conditions go to the core: the title and text are for people, and may be long. */
export function checkScene(core, scene) {
  return core.checkTask({ conditions: scene.task.conditions }, animationSpec(scene));
}
