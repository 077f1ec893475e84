// Editing on the canvas: pick, drag, add and delete keys, their handles and rotation knobs.
// Picking on the curve uses the core's Curve.nearest.
import * as edits from "./edits.js";
import { trackFor, throughMoment, withTrack } from "./tracks.js";
import { knobPosition, tangentHandle, snapToGrid } from "./draw.js";
import { WORLD } from "./view.js";
import { offBoard } from "./zoom.js";

const KEY_RADIUS = 11; // screen pixels
const HANDLE_RADIUS = 9;
const CURVE_RADIUS = 10;
/** A finger reaches further: on a touch screen every radius is this much larger (a key's
 *  target 33 px across, a handle's 27). */
const TOUCH_REACH = 1.5;

/**
 * What is under the screen point (sx, sy): the nearest pickable thing within its radius, or
 * null. Nearest, not first: on a dense curve another key's rotation knob can lie over the
 * key under the pointer. On a tie a key wins.
 */
export function pick(store, view, sx, sy, reach = 1) {
  const scene = store.scene;
  let best = null;
  let bestD = Infinity;
  const consider = (p, r, hit) => {
    const [x, y] = view.toScreen(p[0], p[1]);
    const d = Math.hypot(x - sx, y - sy);
    if (d <= r * reach && d < bestD) [best, bestD] = [hit, d];
  };
  scene.keys.forEach((k, i) => consider([k.x, k.y], KEY_RADIUS, { type: "key", index: i }));
  // A rotation track (the graph's) keys the angles in time: the keys have no knobs then.
  if (!scene.tracks?.rotation) scene.keys.forEach((k, i) => consider(knobPosition(k, 26, view), HANDLE_RADIUS, { type: "angle", index: i }));
  scene.handles?.forEach((h, s) => [0, 1].forEach((which) => consider(h[which], HANDLE_RADIUS, { type: "handle", index: s, which })));
  scene.tangents?.forEach((t, i) => consider(tangentHandle(scene.keys[i], t), HANDLE_RADIUS, { type: "tangent", index: i }));
  return best;
}

/**
 * The point (x, y) brought onto the board: a key dragged, nudged or added stops at its edge,
 * where it can still be seen and grabbed.
 */
export function onBoard(x, y) {
  return [Math.min(Math.max(x, 0), WORLD.width), Math.min(Math.max(y, 0), WORLD.height)];
}

export class Editor {
  /** `inbetweenAt(sx, sy, radius)`: the time of the onion skin's in-between there, or null;
   *  `snapping()`: whether keys and handles snap to the grid (Alt held: not). */
  constructor(store, view, { onSelect, inbetweenAt = () => null, snapping = () => false }) {
    this.store = store;
    this.view = view;
    this.onSelect = onSelect;
    this.inbetweenAt = inbetweenAt;
    this.snapping = snapping;
    this.active = null;
    this.appended = -1; // the key a click just appended, while it is the selection
    // After Undo or Redo the selected key counts as the last appended: a path being laid
    // out a click a key goes on from it.
    store.on("change", (how) => {
      if (how === "undo" || how === "redo") this.appended = store.selected;
    });
    const c = view.canvas;
    c.addEventListener("pointerdown", (e) => this.down(e));
    c.addEventListener("pointermove", (e) => this.move(e));
    c.addEventListener("pointerup", (e) => this.up(e));
    c.addEventListener("pointercancel", (e) => this.up(e));
    c.addEventListener("keydown", (e) => this.key(e));
  }

  local(e) {
    const r = this.view.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  select(i) {
    this.store.selected = i;
    this.appended = -1;
    this.onSelect(i);
  }

  down(e) {
    if (e.button !== 0) return;
    // The keys below act on what was clicked (preventDefault below stops the browser's focus).
    this.view.canvas.focus({ preventScroll: true });
    const [sx, sy] = this.local(e);
    const at = this.view.toWorld(sx, sy);
    const { store } = this;
    // A scene opened with keys beyond the board is edited where it lies; any other keeps its
    // keys on the board.
    this.free = offBoard(store.scene);
    const [x, y] = this.placed(at, e); // where a new key goes
    store.beginDrag();
    const reach = e.pointerType === "touch" ? TOUCH_REACH : 1;
    let hit = pick(store, this.view, sx, sy, reach);
    const moment = hit ? null : this.inbetweenAt(sx, sy, HANDLE_RADIUS * reach);
    if (moment !== null) {
      // An in-between of the onion skin: dragged along the path, it retimes the motion.
      try {
        hit = { type: "inbetween", time: moment, timing: trackFor(store.scene, store.animation, "timing") };
      } catch (err) {
        store.endDrag();
        return store.emit("error", new Error(`Retime: ${err.message}`));
      }
    } else if (!hit) {
      // Near the curve: a new key in that segment; elsewhere: a new last key, unless a key
      // is selected, which a click on empty canvas deselects instead.
      const { u, distance } = store.curve.nearest(at);
      const m = store.curve.segmentCount;
      let next;
      if (distance * this.view.scale <= CURVE_RADIUS * reach) {
        const seg = Math.min(Math.floor(u * m), m - 1);
        next = edits.insertKey(store.scene, seg, u * m - seg, x, y, store.core);
      } else if (store.selected >= 0 && store.selected !== this.appended) {
        this.select(-1);
        return store.endDrag();
      } else {
        next = edits.appendKey(store.scene, x, y, store.core);
      }
      if (!store.drag(next)) return store.endDrag();
      hit = { type: "key", index: this.added(next) };
      this.select(hit.index);
      // A key just appended by a click stays selected, and the next click off the curve
      // appends another (laying out a path is a click a key); any other selection, a
      // click there deselects.
      this.appended = store.selected;
    } else if (hit.type === "key" || hit.type === "angle") {
      this.select(hit.index);
    }
    this.active = hit;
    this.view.canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
  }

  /** The index of the key an insertion added: the first that differs from before the drag. */
  added(next) {
    return addedIndex(JSON.parse(this.store.dragStart).keys, next.keys);
  }

  move(e) {
    if (!this.active) return;
    const at = this.view.toWorld(...this.local(e));
    const [x, y] = this.placed(at, e);
    const { store } = this;
    const a = this.active;
    const s = store.scene;
    if (a.type === "key") store.drag(edits.moveKey(s, a.index, x, y));
    else if (a.type === "handle") store.drag(edits.moveHandle(s, a.index, a.which, x, y));
    else if (a.type === "tangent") store.drag(edits.moveTangent(s, a.index, x, y));
    else if (a.type === "inbetween") store.drag(withTrack(s, "timing", throughMoment(a.timing, a.time, this.fractionAt(at, a))));
    else if (a.type === "angle") {
      const k = s.keys[a.index];
      store.drag(edits.setAngle(s, a.index, Math.atan2(y - k.y, x - k.x)));
    }
  }

  /** Where a key or handle under the pointer at world point `at` goes: on the grid when
   *  snapping (unless Alt is held), and on the board unless the scene lies beyond it. */
  placed(at, e) {
    const p = this.snapping() && !e.altKey ? snapToGrid(...at) : at;
    return this.free ? p : onBoard(...p);
  }

  /**
   * The fraction of the path's length at the curve point nearest to `at`, on the lap of
   * the timing at the in-between's moment (a closed path goes round more than once).
   */
  fractionAt(at, a) {
    const { curve } = this.store;
    const len = curve.length() || 1;
    const f = curve.distanceAt(curve.nearest(at).u) / len;
    const now = this.store.animation.distanceAt(a.time) / len;
    return curve.closed ? f + Math.round(now - f) : f;
  }

  /** The gesture in progress called off: what it did so far is undone, nothing selected. */
  cancel() {
    if (!this.active && this.store.dragStart === null) return;
    this.active = null;
    this.store.cancelDrag();
    this.select(-1);
  }

  up() {
    if (!this.active && this.store.dragStart === null) return;
    this.active = null;
    this.store.endDrag();
  }

  /** The canvas is one tab stop: Tab leaves it, and the keys below work inside. */
  key(e) {
    const { store } = this;
    const i = store.selected;
    const n = store.scene.keys.length;
    if (e.key === "]" || e.key === "[") {
      const step = e.key === "]" ? 1 : -1;
      this.select(i < 0 ? (step > 0 ? 0 : n - 1) : (i + step + n) % n);
    } else if (e.key === "Enter" || e.key === "+" || e.key === "Insert") {
      this.addKey();
    } else if (e.key === "Escape") {
      this.select(-1);
    } else if (i >= 0 && (e.key === "Delete" || e.key === "Backspace")) {
      const next = edits.deleteKey(store.scene, i);
      if (!next) store.emit("error", new Error(`Delete: a ${store.scene.kind} curve here needs every one of its ${n} keys`));
      else if (store.commit(next)) this.select(Math.min(i, next.keys.length - 1));
    } else {
      const step = (e.shiftKey ? 10 : 1) / this.view.scale;
      const d = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[e.key];
      if (!d || i < 0) return;
      const k = store.scene.keys[i];
      // A key on the board stays on it; one opened beyond it moves by the step, not onto it.
      const [bx, by] = onBoard(k.x, k.y);
      const to = [k.x + d[0], k.y + d[1]];
      store.commit(edits.moveKey(store.scene, i, ...(bx === k.x && by === k.y ? onBoard(...to) : to)));
    }
    e.preventDefault();
  }

  /** A key from the keyboard: on the curve after the selected key (mid-segment), or, with
   *  none selected, appended at the middle of the board; on the board either way. */
  addKey() {
    const { store } = this;
    const scene = store.scene;
    const i = store.selected;
    const m = store.curve.segmentCount;
    let next;
    if (i >= 0) {
      const seg = Math.min(i, m - 1);
      const at = store.curve.pointAt((seg + 0.5) / m);
      const [x, y] = offBoard(scene) ? at : onBoard(...at); // a far scene is edited where it lies
      next = edits.insertKey(scene, seg, 0.5, x, y, store.core);
    } else {
      next = edits.appendKey(scene, WORLD.width / 2, WORLD.height / 2, store.core);
    }
    if (store.commit(next)) this.select(addedIndex(scene.keys, next.keys));
  }
}

/** The index of the key an insertion added: the first that differs from `before`. */
function addedIndex(before, after) {
  const i = after.findIndex((k, j) => !before[j] || before[j].x !== k.x || before[j].y !== k.y);
  return i < 0 ? after.length - 1 : i;
}
