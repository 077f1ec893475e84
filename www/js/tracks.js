// The scene's tracks (`scene.tracks`: name → the core's track spec data) and their edits.
// Each edit takes a scene and returns a new one. The values of a track between its keys,
// its found handles and its overshoot are the core's (Track.resolvedKeys, valueAt).
//
// Names: "timing" (the fraction of the path's length travelled, against time: in place of
// speed, ease and key times), "rotation" (the keys' angles in radians, against time),
// "scale", and any other channel (a number against time: "opacity" is drawn as the object's).

/** The tracks the graph offers, in its order, with their units and the span a fit shows
 *  at the least (so that a flat track is not magnified into noise). */
export const CHANNELS = {
  timing: { label: "timing", unit: "% of the path", factor: 100, span: 1 },
  rotation: { label: "rotation", unit: "°", factor: 180 / Math.PI, span: Math.PI / 2 },
  scale: { label: "scale", unit: "×", factor: 1, span: 0.5 },
  opacity: { label: "opacity", unit: "", factor: 1, span: 1 },
};

/** A channel's description; one the playground does not know is a plain number. */
export const channelOf = (name) => (Object.hasOwn(CHANNELS, name) ? CHANNELS[name] : { label: name, unit: "", factor: 1, span: 1 });

/** The scene's own track `name`, or null (never an inherited property: a channel may be
 *  called "constructor"). */
export const ownTrack = (scene, name) => (scene.tracks && Object.hasOwn(scene.tracks, name) ? scene.tracks[name] : null);

/** A value with its unit as the graph writes it: "42 %", "27.8°", "1.2×", "0.5". */
export function withUnit(v, name, digits = 2) {
  const c = channelOf(name);
  const x = (v * c.factor).toFixed(digits);
  return c.unit === "" ? x : c.unit.startsWith("%") ? `${x} %` : `${x}${c.unit}`;
}

/** The least gap between two keys' times, in seconds: what a drag keeps between them. */
export const KEY_GAP = 1e-3;

/** The handle modes, and the interpolations a key can have besides the eases. */
export const HANDLE_MODES = ["auto-clamped", "auto", "aligned", "free", "vector", "monotone", "tcb"];
export const INTERPOLATIONS = ["bezier", "linear", "hold"];

const clone = (x) => structuredClone(x);

/** The scene with track `name` set to `data` (or removed, for null). */
export function withTrack(scene, name, data) {
  const tracks = { ...(scene.tracks ?? {}) };
  if (data) tracks[name] = data;
  else delete tracks[name];
  return { ...scene, tracks: Object.keys(tracks).length ? tracks : null };
}

/**
 * Track `name` of the scene as it plays now, as data: its own, or one the core makes of
 * what plays in its place (the timing with a key at each joint; the angles and scales as
 * `toTracks` keys them). `animation` is the scene's built Animation. Throws the core's
 * error when the timing cannot be keyed (a steps ease).
 */
export function trackFor(scene, animation, name) {
  const own = ownTrack(scene, name);
  if (own) return own;
  if (name === "timing" || name === "rotation" || name === "scale") {
    const data = animation.trackData(name);
    // The same keys, with the handle mode the graph's drags keep (free: as made).
    return { keys: data.keys, before: data.before, after: data.after };
  }
  return { keys: [{ time: 0, value: 1 }, { time: scene.duration, value: 1 }] };
}

/** A key's handles as the core resolved them: [in, out], each [dt, dv]. */
const sides = (resolved, i) => [[...resolved[i].in], [...resolved[i].out]];

/**
 * Move the keys `indices` of `data` by `dt` in time and `dv` in value, each kept at least
 * KEY_GAP from its unmoved neighbours (the moved ones keep their order and spacing) and,
 * when `within` = [t0, t1] is given, inside it (the cycle: a key beyond it would only
 * shape the extrapolation, out of sight).
 */
export function moveKeys(data, indices, dt, dv, within = null) {
  const next = clone(data);
  const keys = next.keys;
  const moved = new Set(indices);
  // The most the block may move: the nearest unmoved key on each side of every moved one.
  let lo = -Infinity;
  let hi = Infinity;
  for (const i of moved) {
    let a = i - 1;
    while (a >= 0 && moved.has(a)) a--;
    let b = i + 1;
    while (b < keys.length && moved.has(b)) b++;
    const first = i - 1 === a; // the first of its run
    const last = i + 1 === b;
    if (first && a >= 0) lo = Math.max(lo, keys[a].time + KEY_GAP - keys[i].time);
    if (last && b < keys.length) hi = Math.min(hi, keys[b].time - KEY_GAP - keys[i].time);
  }
  if (within) {
    const times = [...moved].map((i) => keys[i].time);
    lo = Math.max(lo, Math.min(0, within[0] - Math.min(...times)));
    hi = Math.min(hi, Math.max(0, within[1] - Math.max(...times)));
  }
  const shift = Math.min(Math.max(dt, lo), hi);
  for (const i of moved) {
    keys[i].time += lo > hi ? 0 : shift;
    keys[i].value += dv;
  }
  return next;
}

/**
 * Set the `side` handle ("in" or "out") of key `i` to `[dt, dv]`, the other as the mode
 * says: a `free` key (or any with `broken`, an Alt-drag) keeps it; any other becomes
 * `aligned`, the other handle turned opposite (its length kept, as the core aligns).
 * `resolved` is the track's resolvedKeys(), for the handles of a key that had them found.
 * A handle keeps its side of the key in time, and a length in time (so that a timing track
 * never gets an infinite speed).
 */
export function setHandle(data, resolved, i, side, [dt, dv], broken) {
  const next = clone(data);
  const k = next.keys[i];
  const [hin, hout] = sides(resolved, i);
  // A handle keeps a length in time: dragged onto its key (or past it), it lies flat at
  // the least length rather than keep a value offset that would make the slope huge.
  const min = KEY_GAP / 3;
  const h = side === "in" ? (dt <= -min ? [dt, dv] : [-min, 0]) : dt >= min ? [dt, dv] : [min, 0];
  const free = broken || k.handles === "free";
  let other = side === "in" ? hout : hin;
  if (!free) {
    const len = Math.hypot(...other) || Math.hypot(...h);
    const s = len / Math.hypot(...h);
    other = [-h[0] * s, -h[1] * s];
  }
  k.handles = free ? "free" : "aligned";
  [k.in, k.out] = side === "in" ? [h, other] : [other, h];
  delete k.tension;
  delete k.continuity;
  delete k.bias;
  return next;
}

/**
 * Key `i` with the slopes `inSlope` and `outSlope` (value per second; null keeps a side's),
 * its handles' lengths in time kept: what the speed graph drags.
 */
export function setSlopes(data, resolved, i, inSlope, outSlope) {
  const next = clone(data);
  const k = next.keys[i];
  const [hin, hout] = sides(resolved, i);
  const min = KEY_GAP / 3;
  const tin = Math.min(hin[0], -min);
  const tout = Math.max(hout[0], min);
  const a = inSlope ?? hin[1] / tin;
  const b = outSlope ?? hout[1] / tout;
  k.handles = a === b ? "aligned" : "free";
  k.in = [tin, a * tin];
  k.out = [tout, b * tout];
  return next;
}

/** The keys `indices` with the handle mode `mode`; free and aligned take the handles as the
 *  core found them, tcb starts at 0, 0, 0 (its sliders: `setTcb`). */
export function setHandleMode(data, resolved, indices, mode) {
  const next = clone(data);
  for (const i of indices) {
    const k = next.keys[i];
    for (const f of ["in", "out", "tension", "continuity", "bias"]) delete k[f];
    k.handles = mode;
    if (mode === "free" || mode === "aligned") [k.in, k.out] = sides(resolved, i);
    if (mode === "tcb") Object.assign(k, { tension: 0, continuity: 0, bias: 0 });
  }
  return next;
}

/** The keys `indices` as tcb keys with `field` (tension, continuity or bias) set to
 *  `value`, each keeping its other two (0 for a key that was not tcb). */
export function setTcb(data, indices, field, value) {
  const next = clone(data);
  for (const i of indices) {
    const k = next.keys[i];
    const was = k.handles === "tcb" || (k.handles === undefined && data.handles === "tcb");
    const tcb = { tension: 0, continuity: 0, bias: 0 };
    if (was) for (const f of Object.keys(tcb)) tcb[f] = k[f] ?? 0;
    for (const f of ["in", "out"]) delete k[f];
    Object.assign(k, tcb, { handles: "tcb", [field]: value });
  }
  return next;
}

/** The keys `indices` with the interpolation `interpolation` after them (a name or an ease). */
export function setInterpolation(data, indices, interpolation) {
  const next = clone(data);
  for (const i of indices) next.keys[i].interpolation = interpolation;
  return next;
}

/**
 * A new key at `time` with `value` and handle mode `handles`, between its neighbours; their
 * given handles facing it keep their slopes, shortened to a third of the new stretch (so
 * that no handle reaches past the new key). The new key's index, and the data.
 */
export function insertKey(data, time, value, handles = "auto-clamped") {
  const next = clone(data);
  const keys = next.keys;
  let i = keys.findIndex((k) => k.time > time);
  if (i < 0) i = keys.length;
  const near = [keys[i - 1], keys[i]].filter(Boolean);
  if (near.some((k) => Math.abs(k.time - time) < KEY_GAP)) return { index: -1, data };
  const key = { time, value, handles };
  const prev = keys[i - 1];
  if (prev) key.interpolation = prev.interpolation;
  const fit = (k, side, span) => {
    const h = k?.[side];
    if (!h || Math.abs(h[0]) <= span / 3) return;
    const s = span / 3 / Math.abs(h[0]);
    k[side] = [h[0] * s, h[1] * s];
  };
  if (prev) fit(prev, "out", time - prev.time);
  if (keys[i]) fit(keys[i], "in", keys[i].time - time);
  keys.splice(i, 0, key);
  return { index: i, data: next };
}

/** The data without the keys `indices`; null when that would leave fewer than `least`. */
export function deleteKeys(data, indices, least = 1) {
  const gone = new Set(indices);
  const keys = data.keys.filter((_, i) => !gone.has(i));
  if (keys.length < least || keys.length === data.keys.length) return null;
  return { ...clone(data), keys: clone(keys) };
}

/** The fewest keys a track keeps: a timing needs two to go anywhere. */
export const leastKeys = (name) => (name === "timing" ? 2 : 1);

/**
 * The timing through (`time`, `value`), monotone: what dragging an in-between along the path
 * does. The key at that moment (or a new monotone one) gets the value; keys between it and
 * where it went that would make the object go back are dropped (the first and the last
 * key stay, and bound the value).
 */
export function throughMoment(data, time, value) {
  const rest = data.keys.filter((k) => Math.abs(k.time - time) >= KEY_GAP);
  const [first, last] = [rest[0], rest.at(-1)];
  const inside = first && last && first.time < time && time < last.time;
  const v = inside ? Math.min(Math.max(value, Math.min(first.value, last.value)), Math.max(first.value, last.value)) : value;
  const up = !inside || last.value >= first.value;
  const keys = rest.filter((k) => k === first || k === last || (k.time < time ? (up ? k.value <= v : k.value >= v) : (up ? k.value >= v : k.value <= v)));
  return insertKey({ ...data, keys }, time, v, "monotone").data;
}
