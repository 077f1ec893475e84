// Edits of a scene: each takes a scene and returns a new one, leaving the old untouched
// (the undo history keeps it). Geometry that needs the curve asks the core.
import { segmentCount, minKeys, pathSpec, straightHandles, keepJoint, keepJointsAt, longerHandle } from "./scene.js";

const clone = (scene) => structuredClone(scene);

/** Key times follow an edit of the keys only where joints and keys correspond. */
function keyTimesSpliced(scene, f) {
  if (!scene.keyTimes || scene.kind === "bspline") return null;
  const kt = [...scene.keyTimes];
  f(kt);
  return kt;
}

export function moveKey(scene, i, x, y) {
  const next = clone(scene);
  const k = next.keys[i];
  const [dx, dy] = [x - k.x, y - k.y];
  k.x = x;
  k.y = y;
  if (next.handles) {
    // A key carries its two handles along, as in every vector editor.
    const m = next.handles.length;
    const n = next.keys.length;
    if (i < m) next.handles[i][0] = [next.handles[i][0][0] + dx, next.handles[i][0][1] + dy];
    const before = next.closed ? (i + n - 1) % n : i - 1;
    if (before >= 0 && before < m) {
      next.handles[before][1] = [next.handles[before][1][0] + dx, next.handles[before][1][1] + dy];
    }
  }
  return next;
}

/**
 * Bézier handle `which` (0: the segment's first inner point, its start key's out handle;
 * 1: its second, its end key's in handle) of segment `segment` moved to (x, y); the other
 * handle at that key follows its joint mode (JOINT_MODES).
 */
export function moveHandle(scene, segment, which, x, y) {
  const next = clone(scene);
  next.handles[segment][which] = [x, y];
  const j = which === 0 ? segment : (segment + 1) % next.keys.length;
  keepJoint(next, j, which === 0 ? "out" : "in");
  return next;
}

/** Key `j` of a Bézier scene with joint mode `mode`; its shorter handle follows the longer
 *  (so that a handle dragged onto its key is pulled out again by a mirrored or aligned mode). */
export function setJoint(scene, j, mode) {
  const next = clone(scene);
  if (mode === "free") delete next.keys[j].joint;
  else next.keys[j].joint = mode;
  keepJoint(next, j, longerHandle(next, j));
  return next;
}

/** Hermite: the tangent handle is drawn at key + tangent / 3 (the Bézier point). */
export function moveTangent(scene, i, x, y) {
  const next = clone(scene);
  const k = next.keys[i];
  next.tangents[i] = [3 * (x - k.x), 3 * (y - k.y)];
  return next;
}

export function setAngle(scene, i, angle) {
  const next = clone(scene);
  next.keys[i].angle = angle;
  return next;
}

export function setScale(scene, i, scale) {
  const next = clone(scene);
  next.keys[i].scale = scale;
  return next;
}

/**
 * A key at (x, y) inserted into segment `seg` at local `t` (from Curve.nearest), keeping
 * the shape where the kind allows: a Bézier segment is split exactly by de Casteljau.
 */
export function insertKey(scene, seg, t, x, y, core) {
  const next = clone(scene);
  const n = next.keys.length;
  const neighbour = next.keys[seg % n];
  const key = { x, y, angle: neighbour.angle, scale: neighbour.scale };
  if (next.kind === "bezier") {
    const c = new core.Curve(pathSpec(scene));
    const m = c.segmentCount;
    const [a, b] = c.split((seg + t) / m);
    c.free();
    next.handles.splice(seg, 1, [[a[2], a[3]], [a[4], a[5]]], [[b[2], b[3]], [b[4], b[5]]]);
    key.x = a[6];
    key.y = a[7];
    // The split keeps the shape: the new key's handles are collinear (aligned), and the
    // neighbours' handles into the segment are shortened, so a mirrored one is aligned now.
    key.joint = "aligned";
    for (const k of [next.keys[seg % n], next.keys[(seg + 1) % n]]) if (k.joint === "mirrored") k.joint = "aligned";
  }
  if (next.kind === "hermite") {
    const c = new core.Curve(pathSpec(scene));
    next.tangents.splice(seg + 1, 0, [...c.derivativeAt((seg + t) / c.segmentCount, 1)]);
    c.free();
  }
  const at = next.kind === "bspline" ? Math.min(Math.max(seg, 1), n - 1) : seg + 1;
  next.keys.splice(at, 0, key);
  next.keyTimes = keyTimesSpliced(scene, (kt) => {
    kt.splice(seg + 1, 0, kt[seg] + t * (kt[seg + 1] - kt[seg]));
  });
  return next;
}

/** A key appended after the last one (open) or before the seam (closed). */
export function appendKey(scene, x, y, core) {
  const next = clone(scene);
  const last = next.keys[next.keys.length - 1];
  const key = { x, y, angle: last.angle, scale: last.scale };
  next.keys.push(key);
  if (next.kind === "hermite") next.tangents.push([...next.tangents[next.tangents.length - 1]]);
  if (next.kind === "bezier") {
    const j = next.keys.length - 2; // the key before the new one
    if (next.closed) {
      // The closing segment now runs last → new → first.
      next.handles[next.handles.length - 1] = straightHandles(last, key, core);
      next.handles.push(straightHandles(key, next.keys[0], core));
      keepJointsAt(next, [[j, "in"], [0, "out"]]);
    } else {
      next.handles.push(straightHandles(last, key, core));
      keepJointsAt(next, [[j, "in"]]);
    }
  }
  next.keyTimes = null;
  return next;
}

/** The scene without key `i`, or null when the kind needs every key that is left. */
export function deleteKey(scene, i) {
  if (scene.keys.length <= minKeys(scene)) return null;
  const next = clone(scene);
  const n = next.keys.length;
  next.keys.splice(i, 1);
  if (next.tangents) next.tangents.splice(i, 1);
  if (next.handles) {
    // The segments before and after the key merge: keep their outer handles.
    const m = next.handles.length;
    if (!next.closed && i === 0) next.handles.splice(0, 1);
    else if (!next.closed && i === n - 1) next.handles.splice(m - 1, 1);
    else {
      const before = (i + n - 1) % n;
      const merged = [next.handles[before][0], next.handles[i % m][1]];
      next.handles[before] = merged;
      next.handles.splice(i % m, 1);
    }
  }
  next.keyTimes = keyTimesSpliced(scene, (kt) => {
    const j = Math.min(Math.max(i, 1), kt.length - 2);
    kt.splice(j, 1);
  });
  if (next.keyTimes && next.keyTimes.length !== segmentCount(next) + 1) next.keyTimes = null;
  return next;
}

/** Key times with joint `j` moved to `time`, kept strictly between its neighbours. */
export function retime(scene, j, time) {
  const m = segmentCount(scene);
  const kt = scene.keyTimes ? [...scene.keyTimes] : Array.from({ length: m + 1 }, (_, i) => (scene.duration * i) / m);
  if (j <= 0 || j >= m) return scene;
  const gap = scene.duration * 1e-3;
  kt[j] = Math.min(Math.max(time, kt[j - 1] + gap), kt[j + 1] - gap);
  return { ...clone(scene), keyTimes: kt };
}

/** The scene with a new duration; key times scale with it, and so do its tracks' times and
 *  their handles' lengths in time (tracks run in the time within the cycle). */
export function withDuration(scene, duration) {
  const next = clone(scene);
  const r = duration / scene.duration;
  if (next.keyTimes) next.keyTimes = next.keyTimes.map((t) => t * r);
  next.duration = duration;
  if (next.keyTimes) next.keyTimes[next.keyTimes.length - 1] = duration;
  for (const t of Object.values(next.tracks ?? {})) {
    for (const k of t.keys) {
      k.time *= r;
      for (const side of ["in", "out"]) if (k[side]) k[side] = [k[side][0] * r, k[side][1]];
    }
  }
  return next;
}
