// The scene: what a person edits, kept as plain data, and its conversion to and from the
// core's Animation spec. Exported files and share links carry { format, version, animation }.
//
// Every kind keeps the same keys (the points a person places). Kind-specific extras live
// beside them: a tangent per key for hermite, two inner control points per segment for
// bezier. Converting between kinds uses the core (toBezier, derivativeAt), never page math.

import { kindRules } from "../pkg/inbetween.js";

export const FORMAT = "inbetween-scene";

/**
 * How a Bézier key's two handles move together (its `joint`; "free" when absent):
 * "mirrored" — opposite and of one length (C1 where the segments meet), "aligned" —
 * opposite, each its own length (G1: one tangent direction), "free" — each its own (C0: a
 * corner).
 */
export const JOINT_MODES = ["mirrored", "aligned", "free"];
export const VERSION = 1;

/** The kinds, as the core names them. */
export const KIND_NAMES = ["linear", "hermite", "bezier", "bspline", "catmull-rom", "natural"];

export const DEFAULT_SCENE = Object.freeze({
  kind: "catmull-rom",
  closed: true,
  alpha: 0.5,
  tension: 0,
  clamped: true,
  keys: [
    { x: 170, y: 300, angle: 0, scale: 1 },
    { x: 330, y: 120, angle: 0, scale: 1.3 },
    { x: 560, y: 170, angle: 0, scale: 1 },
    { x: 800, y: 110, angle: 0, scale: 1.6 },
    { x: 780, y: 440, angle: 0, scale: 1 },
    { x: 480, y: 480, angle: 0, scale: 0.8 },
    { x: 300, y: 420, angle: 0, scale: 1 },
  ],
  tangents: null,
  handles: null,
  duration: 6,
  keyTimes: null,
  speed: "keyed",
  ease: "linear",
  loop: "repeat",
  orient: "path",
  title: "",
  tracks: null,
});

export function defaultScene() {
  return structuredClone(DEFAULT_SCENE);
}

let rules = null;

/**
 * The core's rule of point counts for the scene's kind and shape (`kindRules()`, read once
 * the core is loaded): `n ≥ minPoints` points, with `n + offset` a multiple of `per`, make
 * `(n + offset) / per` segments.
 */
export function countRule(scene) {
  rules ??= kindRules();
  const shape = (scene.closed ? 1 : 0) + (scene.kind === "bspline" && !scene.clamped ? 2 : 0);
  const i = 3 * (4 * KIND_NAMES.indexOf(scene.kind) + shape);
  return { minPoints: rules[i], per: rules[i + 1], offset: rules[i + 2] };
}

/** How many points the core is given for `n` keys: bezier's keys carry two handles each. */
function pointsFor(scene, n) {
  if (scene.kind !== "bezier") return n;
  return scene.closed ? 3 * n : 3 * n - 2;
}

/** Segments of the scene's path, by the core's rule. */
export function segmentCount(scene) {
  const r = countRule(scene);
  return (pointsFor(scene, scene.keys.length) + r.offset) / r.per;
}

/** The points the core is given: keys, with bezier's inner control points between them. */
export function pathPoints(scene) {
  const keys = scene.keys.map((k) => [k.x, k.y]);
  if (scene.kind !== "bezier") return keys;
  const out = [];
  const m = scene.closed ? keys.length : keys.length - 1;
  for (let i = 0; i < m; i++) out.push(keys[i], scene.handles[i][0], scene.handles[i][1]);
  if (!scene.closed) out.push(keys[keys.length - 1]);
  return out;
}

/** For each core point, the key it belongs to (bezier handles belong to their nearer key). */
export function pointOwners(scene) {
  const n = scene.keys.length;
  if (scene.kind !== "bezier") return scene.keys.map((_, i) => i);
  const out = [];
  const m = scene.closed ? n : n - 1;
  for (let i = 0; i < m; i++) out.push(i, i, (i + 1) % n);
  if (!scene.closed) out.push(n - 1);
  return out;
}

/** The path spec of the scene. */
export function pathSpec(scene) {
  const spec = { kind: scene.kind, points: pathPoints(scene), closed: scene.closed };
  if (scene.kind === "catmull-rom") Object.assign(spec, { alpha: scene.alpha, tension: scene.tension });
  if (scene.kind === "bspline") spec.clamped = scene.clamped;
  if (scene.kind === "hermite") spec.tangents = scene.tangents;
  return spec;
}

/**
 * The Animation spec of the scene. Its tracks (`scene.tracks`, edited in the graph) take the
 * place of what they key: `timing` of the speed, ease and key times; `rotation` of the keys'
 * angles; `scale` of their scales; any other is a channel of its own.
 */
export function animationSpec(scene) {
  const owners = pointOwners(scene);
  const { timing, rotation, ...channels } = scene.tracks ?? {};
  const spec = {
    path: pathSpec(scene),
    duration: scene.duration,
    loop: scene.loop,
    orient: scene.orient,
    rotations: rotation ?? owners.map((i) => scene.keys[i].angle),
    channels: { scale: owners.map((i) => scene.keys[i].scale), ...channels },
  };
  if (timing) spec.timing = timing;
  else Object.assign(spec, { speed: scene.speed, ease: scene.ease }, scene.keyTimes && { keyTimes: scene.keyTimes });
  return spec;
}

/**
 * The core's Animation and Curve of a scene; throws the core's Error (leaking neither).
 * The animation's per-key angles and scales become tracks of their own (`toTracks`: the
 * same motion, to rounding under keyed speed and the linear ease, within 1e-6 otherwise);
 * a timing no track can follow in 2^17 keys keeps them per key, which looks the same.
 */
export function buildScene(core, scene) {
  let animation = new core.Animation(animationSpec(scene));
  try {
    const tracked = animation.toTracks();
    animation.free();
    animation = tracked;
  } catch (e) {
    if (!/^animation: /.test(e?.message)) {
      animation.free();
      throw e;
    }
  }
  try {
    return { animation, curve: new core.Curve(pathSpec(scene)) };
  } catch (e) {
    animation.free();
    throw e;
  }
}

/** The exported document. */
export function toDocument(scene) {
  const doc = { format: FORMAT, version: VERSION, animation: animationSpec(scene) };
  if (scene.title) doc.title = scene.title;
  // An exercise the scene carries (task.js; the core checks it).
  if (scene.task) doc.task = structuredClone(scene.task);
  // A Bézier's joints: how its two handles move together at each key (JOINT_MODES).
  if (scene.kind === "bezier" && scene.keys.some((k) => (k.joint ?? "free") !== "free")) {
    doc.joints = scene.keys.map((k) => k.joint ?? "free");
  }
  return doc;
}

/**
 * The animation's tracks as the scene keeps them (`timing`, `rotation`, and the channels
 * given as tracks), or null; throws on what the playground cannot edit: a channel other than
 * the scale given per point, or a track of vectors. Refused, named, rather than dropped: a
 * file or link opened here and saved again must not lose them.
 */
function tracksOf(a) {
  const tracks = {};
  const track = (v) => v !== undefined && v !== null && !Array.isArray(v);
  if (track(a.timing)) tracks.timing = a.timing;
  if (track(a.rotations)) tracks.rotation = a.rotations;
  for (const [name, v] of Object.entries(a.channels ?? {})) {
    if (!track(v)) {
      if (name !== "scale") throw new Error(`animation.channels.${name}: the playground keeps channels other than the scale as tracks (keys of their own), not one value per point`);
      continue;
    }
    if (name === "timing" || name === "rotation") throw new Error(`animation.channels.${name}: the playground names its own ${name} so; rename the channel`);
    tracks[name] = v;
  }
  for (const [name, t] of Object.entries(tracks)) {
    if (t.keys.some((k) => typeof k.value !== "number")) throw new Error(`animation.${fieldOf(name)}: the playground edits tracks of numbers`);
  }
  return Object.keys(tracks).length ? structuredClone(tracks) : null;
}

/** Where a scene track lives in the Animation spec. */
export const fieldOf = (name) => (name === "timing" ? "timing" : name === "rotation" ? "rotations" : `channels.${name}`);

/**
 * A scene from an exported document. Throws an Error naming what is wrong; `validate`
 * (the core's Animation constructor) has the last word on every number.
 */
export function fromDocument(doc, validate) {
  if (typeof doc !== "object" || doc === null || Array.isArray(doc)) throw new Error("scene: must be a JSON object");
  if (doc.format !== FORMAT) throw new Error(`format: must be "${FORMAT}"`);
  if (doc.version !== VERSION) throw new Error(`version: must be ${VERSION}, got ${JSON.stringify(doc.version)}`);
  if (doc.title !== undefined && typeof doc.title !== "string") throw new Error("title: must be a string");
  const task = doc.task;
  if (task !== undefined && (typeof task !== "object" || task === null || Array.isArray(task) || !Array.isArray(task.conditions))) {
    throw new Error("task: must be a task object { conditions: [ … ], title?, text? }");
  }
  const joints = doc.joints;
  const a = doc.animation;
  validate(a); // throws the core's message for anything out of range
  const tracks = tracksOf(a);
  const path = a.path;
  const pts = path.points;
  if (path.points[0].length !== 2) throw new Error("animation.path.points: the playground edits 2D scenes");
  const bezier = path.kind === "bezier";
  const keyIndex = bezier ? pts.map((_, i) => i).filter((i) => i % 3 === 0) : pts.map((_, i) => i);
  const rotations = Array.isArray(a.rotations) ? a.rotations : pts.map(() => 0);
  const scale = Array.isArray(a.channels?.scale) ? a.channels.scale : pts.map(() => 1);
  if (typeof scale[0] !== "number") throw new Error("animation.channels.scale: must be numbers");
  const scene = {
    ...defaultScene(),
    kind: path.kind,
    closed: !!path.closed,
    alpha: path.alpha ?? 0,
    tension: path.tension ?? 0,
    clamped: path.clamped ?? true,
    keys: keyIndex.map((i) => ({ x: pts[i][0], y: pts[i][1], angle: rotations[i], scale: scale[i] })),
    tangents: path.kind === "hermite" ? path.tangents.map((t) => [...t]) : null,
    handles: null,
    duration: a.duration,
    keyTimes: a.keyTimes ?? null,
    speed: a.speed ?? "keyed",
    ease: a.ease ?? "linear",
    loop: a.loop ?? "once",
    orient: a.orient ?? "fixed",
    title: doc.title ?? "",
    tracks,
    ...(task !== undefined && { task: structuredClone(task) }),
  };
  if (joints !== undefined) {
    const rule = `one of ${JOINT_MODES.map((m) => `"${m}"`).join(", ")} per key of a bezier path (${scene.keys.length})`;
    if (!bezier || !Array.isArray(joints) || joints.length !== scene.keys.length) throw new Error(`joints: must be ${rule}`);
    const bad = joints.findIndex((j) => !JOINT_MODES.includes(j));
    if (bad >= 0) throw new Error(`joints[${bad}]: must be ${rule}`);
    scene.keys.forEach((k, i) => joints[i] !== "free" && (k.joint = joints[i]));
  }
  if (bezier) {
    const m = path.closed ? pts.length / 3 : (pts.length - 1) / 3;
    scene.handles = Array.from({ length: m }, (_, i) => [[...pts[3 * i + 1]], [...pts[3 * i + 2]]]);
  }
  return scene;
}

/**
 * The scene as another kind. To Bézier and Hermite the curve is kept exactly where the core's
 * Bézier form of the current curve gives it (every kind to Bézier; to Hermite wherever the
 * curve is C1 in its segments' own t, else the mean of the two one-sided tangents); B-spline
 * keys move to its joints, the points the new curve passes. Other switches keep the keys.
 * Key times stay where the joints do.
 */
export function withKind(scene, kind, core) {
  if (kind === scene.kind) return scene;
  const next = { ...scene, kind, tangents: null, handles: null };
  // Handles made anew are free at every joint (JOINT_MODES), until the person says otherwise.
  if (kind === "bezier") next.keys = scene.keys.map(({ joint, ...k }) => (void joint, k));
  const exact = kind === "bezier" || kind === "hermite";
  if (!exact) {
    if (kind === "bspline" || scene.kind === "bspline") next.keyTimes = null;
    return next;
  }
  const c = new core.Curve(pathSpec(scene));
  const m = c.segmentCount;
  const v = c.toBezier();
  c.free();
  const at = (k) => [v[2 * k], v[2 * k + 1]];
  const joints = scene.closed ? m : m + 1;
  if (scene.kind === "bspline") {
    // The joints become the keys; each takes the angle and scale of the key nearest in order.
    const n = scene.keys.length;
    next.keys = Array.from({ length: joints }, (_, j) => {
      const [x, y] = at(3 * j);
      const near = scene.keys[Math.round((j * (n - 1)) / Math.max(1, joints - 1))];
      return { ...near, x, y };
    });
  }
  if (kind === "bezier") {
    next.handles = Array.from({ length: m }, (_, i) => [at(3 * i + 1), at(3 * i + 2)]);
  } else {
    const out = (j) => (j < m ? [3 * (v[6 * j + 2] - v[6 * j]), 3 * (v[6 * j + 3] - v[6 * j + 1])] : null);
    const inn = (j) => (j > 0 ? [3 * (v[6 * j] - v[6 * j - 2]), 3 * (v[6 * j + 1] - v[6 * j - 1])] : null);
    next.tangents = Array.from({ length: joints }, (_, j) => {
      const a = out(j) ?? inn(j);
      const b = (scene.closed && j === 0 ? inn(m) : inn(j)) ?? a;
      return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    });
  }
  return next;
}

/** The scene with the closed flag changed; a Bézier's segments stay, the seam's is straight. */
export function withClosed(scene, closed, core) {
  const next = { ...scene, closed, keyTimes: null };
  if (scene.kind !== "bezier" || closed === scene.closed) return next;
  const keys = scene.keys;
  if (!closed) {
    next.handles = scene.handles.slice(0, keys.length - 1);
    return next;
  }
  next.handles = [...scene.handles, straightHandles(keys[keys.length - 1], keys[0], core)];
  // The seam's two keys keep their joint modes: each one's new handle follows its old one.
  next.keys = structuredClone(scene.keys);
  next.handles = structuredClone(next.handles);
  return keepJointsAt(next, [[keys.length - 1, "in"], [0, "out"]]);
}

/** Handles for a straight Bézier segment from key p to key q: the core's linear segment. */
export function straightHandles(p, q, core) {
  const c = new core.Curve({ kind: "linear", points: [[p.x, p.y], [q.x, q.y]] });
  const v = c.toBezier();
  c.free();
  return [[v[2], v[3]], [v[4], v[5]]];
}

/**
 * The fewest keys the scene's kind accepts: the core's fewest points, in keys; and a closed
 * Bézier chain keeps two keys, two segments making a lens (one would loop from a key to
 * itself).
 */
export function minKeys(scene) {
  let n = 1;
  while (pointsFor(scene, n) < countRule(scene).minPoints) n++;
  return scene.kind === "bezier" && scene.closed ? Math.max(n, 2) : n;
}

/** Key `j`'s two Bézier handles as [segment, which] pairs: its in and out (null at an end). */
function jointHandles(scene, j) {
  const n = scene.keys.length;
  const m = scene.handles.length;
  const out = j < m ? [j, 0] : null;
  const before = scene.closed ? (j + n - 1) % n : j - 1;
  const inn = before >= 0 && before < m ? [before, 1] : null;
  return { in: inn, out };
}

/**
 * Bring key `j`'s other handle into its joint mode, `lead` ("in" or "out") the one that
 * stays: mirrored, the point reflected through the key; aligned, turned opposite with its
 * length kept. In place, on a scene already cloned.
 */
export function keepJoint(scene, j, lead) {
  const mode = scene.keys[j].joint ?? "free";
  const h = jointHandles(scene, j);
  if (mode === "free" || !h.in || !h.out) return;
  const [ls, lw] = h[lead];
  const [os, ow] = h[lead === "in" ? "out" : "in"];
  const k = scene.keys[j];
  const [px, py] = scene.handles[ls][lw];
  const [qx, qy] = scene.handles[os][ow];
  const [dx, dy] = [px - k.x, py - k.y];
  const d = Math.hypot(dx, dy);
  if (d === 0) return; // a handle on its key has no direction to oppose
  const len = mode === "mirrored" ? d : Math.hypot(qx - k.x, qy - k.y);
  scene.handles[os][ow] = [k.x - (dx / d) * len, k.y - (dy / d) * len];
}

/** Which of key `j`'s handles ("in" or "out") is the longer (out on a tie, or at an end). */
export function longerHandle(scene, j) {
  const h = jointHandles(scene, j);
  if (!h.in || !h.out) return h.out ? "out" : "in";
  const k = scene.keys[j];
  const len = ([s, w]) => Math.hypot(scene.handles[s][w][0] - k.x, scene.handles[s][w][1] - k.y);
  return len(h.in) > len(h.out) ? "in" : "out";
}

/**
 * The joint modes kept at the keys next to a segment made anew (a closed loop's seam, an
 * appended key's segments): each such key's new handle follows its old one. In place.
 */
export function keepJointsAt(scene, keys) {
  for (const [j, lead] of keys) if (scene.keys[j]?.joint) keepJoint(scene, j, lead);
  return scene;
}
