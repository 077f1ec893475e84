// The graph editor: the scene's tracks as value against time, or the path's speed against
// time. Keys and handles are dragged, box-selected, added (double-click) and deleted; each
// key's interpolation and handle mode are chosen; every edit is one undoable edit of the
// scene. What a track does between its keys is the core's: its samples, its found handles
// (resolvedKeys) and its overshoot come from a core Track built from the scene's data.
//
// A track the scene does not have yet (the timing, the angles, the scales as they play now)
// is shown as the core keys it (`trackFor`), its keys hollow; the first edit makes it the
// scene's own.
import { setup } from "./plots.js";
import { phase } from "./timeline.js";
import * as tracks from "./tracks.js";
import { choose } from "./controls.js";

const M = { left: 52, right: 10, top: 10, bottom: 22 };
const HIT = 8; // screen pixels
const COLORS = { timing: "#2458d6", rotation: "#d08a00", scale: "#1f8a4c", opacity: "#8a3ccf" };
const OTHER_COLORS = ["#c93a24", "#0f8b9b", "#9b6a0f", "#b0407a"];
/** A faint track with more keys than this is drawn without them (they would be a smear). */
const FAINT_KEYS = 300;
/** An overshoot smaller than this share of the track's span is rounding, not marked. */
const OVERSHOOT_SHOWN = 1e-6;

/** Tick step for a span: 1, 2 or 5 times a power of ten, about `n` to the span. */
export function tickStep(span, n) {
  const raw = span / n;
  const p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
}

/** A number as an axis shows it: no more digits than the step needs. */
const label = (v, step) => {
  const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  return (Math.abs(v) < step / 2 ? 0 : v).toFixed(Math.min(digits, 6));
};

export class Graph {
  constructor(store, els) {
    this.store = store;
    this.els = els;
    this.active = "timing";
    this.selection = new Set();
    this.speed = false;
    this.time = null; // [t0, t1] shown; null: the cycle
    this.ranges = new Map(); // name -> [v0, v1] shown
    this.cache = new Map(); // name -> { source, data, track, resolved }
    this.gesture = null;
    this.box = null;
    // (The ease "linear" is the linear interpolation, offered once.)
    const eases = store.core.easeNames().filter((n) => n !== "linear").map((n) => [`ease: ${n}`, n]);
    for (const [label, value] of [["bezier", "bezier"], ["linear", "linear"], ["hold", "hold"], ...eases]) {
      const o = document.createElement("option");
      o.value = JSON.stringify(value);
      o.textContent = label;
      els.interpolation.append(o);
    }
    for (const mode of tracks.HANDLE_MODES) els.handles.append(new Option(mode, mode));
    const c = els.canvas;
    c.addEventListener("pointerdown", (e) => this.down(e));
    c.addEventListener("pointermove", (e) => this.move(e));
    c.addEventListener("pointerup", (e) => this.up(e));
    c.addEventListener("pointercancel", (e) => this.up(e));
    c.addEventListener("dblclick", (e) => this.addAt(e));
    c.addEventListener("keydown", (e) => this.key(e));
    c.addEventListener("contextmenu", (e) => e.preventDefault());
    c.addEventListener("wheel", (e) => this.wheel(e), { passive: false });
    els.speed.addEventListener("change", () => {
      this.speed = els.speed.checked;
      if (this.speed) this.activate("timing");
      this.ranges.clear();
      this.render();
    });
    els.compare.addEventListener("change", () => this.render());
    els.delete.addEventListener("click", () => this.deleteSelected());
    els.fit.addEventListener("click", () => {
      this.time = null;
      this.ranges.clear();
    });
    // ("" is the "(mixed)" a selection of different keys shows: nothing to apply.)
    els.interpolation.addEventListener("change", () => els.interpolation.value && this.apply("Interpolation", (d) =>
      tracks.setInterpolation(d, this.keysToChange(d), JSON.parse(els.interpolation.value))));
    els.handles.addEventListener("change", () => els.handles.value && this.apply("Handles", (d, r) =>
      tracks.setHandleMode(d, r, this.keysToChange(d), els.handles.value)));
    for (const f of ["tension", "continuity", "bias"]) {
      // The slider moved sets its own value; each key keeps its other two.
      els[f].addEventListener("change", () => this.apply(f, (d) => tracks.setTcb(d, this.keysToChange(d), f, Number(els[f].value))));
    }
    els.match.addEventListener("click", () => this.apply("Match velocity", (d, r) => {
      const [i] = this.selection;
      const [a, b] = [r[i].in, r[i].out].map(([dt, dv]) => dv / dt);
      return tracks.setSlopes(d, r, i, (a + b) / 2, (a + b) / 2);
    }));
    els.remove.addEventListener("click", () => {
      const name = this.active;
      if (!tracks.ownTrack(store.scene, name)) return;
      if (this.commit(tracks.withTrack(store.scene, name, null))) this.selection.clear();
    });
    els.add.addEventListener("submit", (e) => {
      e.preventDefault();
      const name = els.addName.value.trim();
      if (!/^[A-Za-z][A-Za-z0-9_-]{0,31}$/.test(name)) {
        return store.emit("error", new Error("Add track: a name is a letter, then up to 31 letters, digits, _ or -"));
      }
      if (this.names().includes(name)) return this.activate(name);
      const data = tracks.trackFor(store.scene, store.animation, name);
      if (this.commit(tracks.withTrack(store.scene, name, data))) this.activate(name);
      els.addName.value = "";
    });
    // A change the graph did not make (Undo, Redo, Reset, a file, a tour step) may give the
    // active track other keys, or none: the selection goes.
    this.editing = false;
    store.on("change", (how) => {
      if (!this.editing && how !== "drag") this.selection.clear();
      this.render();
    });
    this.render();
  }

  /** The tracks shown: the timing, the angles and the scales always, then the scene's own. */
  names() {
    return [...new Set(["timing", "rotation", "scale", ...Object.keys(this.store.scene.tracks ?? {})])];
  }

  colorOf(name) {
    if (Object.hasOwn(COLORS, name)) return COLORS[name];
    const own = Object.keys(this.store.scene.tracks ?? {}).filter((n) => !Object.hasOwn(COLORS, n));
    return OTHER_COLORS[Math.max(0, own.indexOf(name)) % OTHER_COLORS.length];
  }

  /**
   * Track `name` as data, its core Track and its resolved keys, remade only when its data
   * (or, for one the scene does not have, the animation it comes from) changes. Throws the
   * core's error (a timing no track can key).
   */
  entry(name) {
    const { store } = this;
    const own = tracks.ownTrack(store.scene, name);
    const source = own ?? store.animation;
    const hit = this.cache.get(name);
    if (hit && hit.source === source) return hit;
    // While the stage is dragged (not the graph), a track made of the motion is not made
    // again at every step (for a 1,000-key path that is 20 ms a track): it follows at the
    // drag's end. The dashed timing, the motion itself, follows live.
    if (hit && !own && !hit.own && store.dragStart !== null && !this.gesture) return hit;
    hit?.free();
    const data = tracks.trackFor(store.scene, store.animation, name);
    const track = new store.core.Track(data);
    // The found handles and the overshoot are asked for only where shown or dragged (each
    // is an object per key across the boundary: 3 ms for 200 keys).
    let resolved = null;
    let overshoot = null;
    let compare = null;
    const e = {
      source, data, track, own: !!own,
      get resolved() {
        return (resolved ??= track.resolvedKeys());
      },
      get overshoot() {
        return (overshoot ??= track.overshoot());
      },
      get compare() {
        return (compare ??= compared(store.core, data));
      },
      free() {
        track.free();
        for (const c of compare ?? []) c.track.free();
      },
    };
    this.cache.set(name, e);
    return e;
  }

  /** Show track `active` (default the timing), as the speed graph when `speed`: what a
   *  tour step asks for. */
  show({ active = "timing", speed = false }) {
    this.time = null;
    this.ranges.clear();
    this.speed = this.els.speed.checked = speed && active === "timing";
    this.activate(active);
  }

  activate(name) {
    if (name !== this.active) this.selection.clear();
    this.active = name;
    if (name !== "timing" && this.speed) this.speed = this.els.speed.checked = false;
    this.render();
  }

  /** The keys an interpolation or handle mode applies to: the selection, else every key. */
  keysToChange(data) {
    return this.selection.size ? [...this.selection] : data.keys.map((_, i) => i);
  }

  /** One undoable edit of the active track by `f(data, resolved)`. */
  apply(label, f) {
    const { store } = this;
    let next;
    try {
      const e = this.entry(this.active);
      next = tracks.withTrack(store.scene, this.active, f(e.data, e.resolved));
    } catch (err) {
      this.render();
      return store.emit("error", new Error(`${label}: ${err.message}`));
    }
    this.commit(next);
  }

  /** Commit a scene the graph made (its selection kept); false when refused. */
  commit(next) {
    this.editing = true;
    try {
      if (this.store.commit(next)) return true;
      this.render();
      return false;
    } finally {
      this.editing = false;
    }
  }

  /**
   * The ease gallery's pick, for the stretches after the timing keys selected here: true
   * when it went there (one undoable edit), false when the scene's ease is the target.
   */
  applyEase(ease) {
    const timed = !!tracks.ownTrack(this.store.scene, "timing");
    if (this.active === "timing" && this.selection.size) {
      this.apply("Ease", (d) => tracks.setInterpolation(d, [...this.selection], ease));
    } else if (timed) {
      this.store.emit("error", new Error("Ease: the timing is a track, whose keys have their own interpolations: select timing keys in the graph editor to give their stretches this ease"));
    } else return false;
    return true;
  }

  // --- geometry -------------------------------------------------------------------------

  /** The times shown: as zoomed, else the cycle and every key of the active track. */
  timeSpan() {
    if (this.time) return this.time;
    let [t0, t1] = [0, this.store.scene.duration];
    try {
      const keys = this.entry(this.active).data.keys;
      [t0, t1] = [Math.min(t0, keys[0].time), Math.max(t1, keys.at(-1).time)];
    } catch {
      // a track the core cannot key shows the cycle
    }
    return [t0, t1];
  }

  /** The value range shown for `name`: as set, else fitted to the track over the cycle. */
  valueSpan(name) {
    if (this.speed && name === "timing") return this.ranges.get("speed") ?? this.fitSpeed();
    const r = this.ranges.get(name);
    if (r) return r;
    const { data, track } = this.entry(name);
    const d = this.store.scene.duration;
    const span = track.range(Math.min(0, data.keys[0].time), Math.max(d, data.keys.at(-1).time));
    const least = tracks.channelOf(name).span;
    let [lo, hi] = [span.min, span.max];
    if (hi - lo < least) [lo, hi] = [(lo + hi) / 2 - least / 2, (lo + hi) / 2 + least / 2];
    const pad = (hi - lo) * 0.08;
    const fitted = [lo - pad, hi + pad];
    this.ranges.set(name, fitted);
    return fitted;
  }

  fitSpeed() {
    const [t0, t1] = this.timeSpan();
    let hi = 0;
    for (let i = 0; i <= 100; i++) hi = Math.max(hi, this.store.animation.speedAt(t0 + ((t1 - t0) * i) / 100));
    const r = [0, (hi || 1) * 1.15];
    this.ranges.set("speed", r);
    return r;
  }

  /** Screen mapping for `name`'s value axis and the shared time axis. */
  axes(name) {
    const { w, h } = this.size;
    const [t0, t1] = this.timeSpan();
    const [v0, v1] = this.valueSpan(name);
    const x = (t) => M.left + ((t - t0) / (t1 - t0)) * (w - M.left - M.right);
    const y = (v) => h - M.bottom - ((v - v0) / (v1 - v0)) * (h - M.top - M.bottom);
    const t = (sx) => t0 + ((sx - M.left) / (w - M.left - M.right)) * (t1 - t0);
    const v = (sy) => v0 + ((h - M.bottom - sy) / (h - M.top - M.bottom)) * (v1 - v0);
    return { x, y, t, v, t0, t1, v0, v1 };
  }

  local(e) {
    const r = this.els.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  /** The key points of the active track on screen: `[{ i, x, y }]`, and their handles. */
  points(name = this.active) {
    const a = this.axes(name);
    const e = this.entry(name);
    const data = e.data;
    if (this.speed) {
      // The speed on each side of each key of the timing, from its handles' slopes.
      const len = this.store.animation.pathLength;
      const out = [];
      const last = data.keys.length - 1;
      data.keys.forEach((k, i) => {
        const r = e.resolved[i];
        const slope = ([dt, dv]) => (dt ? dv / dt : 0);
        // A side's speed is its handle's slope where its stretch is a Bézier (what a drag
        // sets); a linear, held or eased stretch has no handle to drag.
        if (i > 0 && interpolationName(data.keys[i - 1], data) === "bezier") out.push({ i, side: "in", x: a.x(k.time) - 3, y: a.y(Math.abs(slope(r.in)) * len) });
        if (i < last && interpolationName(k, data) === "bezier") out.push({ i, side: "out", x: a.x(k.time) + 3, y: a.y(Math.abs(slope(r.out)) * len) });
      });
      return { keys: out, handles: [] };
    }
    const keys = data.keys.map((k, i) => ({ i, x: a.x(k.time), y: a.y(k.value) }));
    const handles = [];
    for (const i of this.selection) {
      const k = data.keys[i];
      if (!k) continue;
      const r = e.resolved[i];
      const bezierIn = i > 0 && interpolationName(data.keys[i - 1], data) === "bezier";
      const bezierOut = i < data.keys.length - 1 && interpolationName(k, data) === "bezier";
      if (bezierIn) handles.push({ i, side: "in", x: a.x(k.time + r.in[0]), y: a.y(k.value + r.in[1]) });
      if (bezierOut) handles.push({ i, side: "out", x: a.x(k.time + r.out[0]), y: a.y(k.value + r.out[1]) });
    }
    return { keys, handles };
  }

  /** What is under (sx, sy): the nearest key or handle of the active track within reach
   *  (a key on a tie: a handle dragged onto its key leaves the key grabbable), or null. The
   *  other tracks are context: their buttons make them active. */
  hit(sx, sy, reach = 1) {
    const d = (p) => Math.hypot(p.x - sx, p.y - sy);
    let best = null;
    const consider = (p, type) => {
      if (d(p) <= HIT * reach && (!best || d(p) < d(best) || (d(p) === d(best) && type === "key"))) best = { type, ...p };
    };
    const { keys, handles } = this.points();
    for (const k of keys) consider(k, "key");
    for (const h of handles) consider(h, "handle");
    return best;
  }

  // --- gestures -------------------------------------------------------------------------

  down(e) {
    const { store } = this;
    const [sx, sy] = this.local(e);
    this.els.canvas.focus({ preventScroll: true });
    this.els.canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    if (e.button === 1 || e.button === 2) {
      this.gesture = { type: "pan", sx, sy, time: this.timeSpan(), values: this.valueSpan(this.active) };
      return;
    }
    if (e.button !== 0) return;
    let hit;
    try {
      hit = this.hit(sx, sy, e.pointerType === "touch" ? 1.5 : 1); // a finger reaches further
    } catch (err) {
      return store.emit("error", err);
    }
    if (!hit) {
      this.box = { x0: sx, y0: sy, x1: sx, y1: sy, add: e.shiftKey };
      return;
    }
    if (hit.type === "key" && !this.selection.has(hit.i)) {
      if (!e.shiftKey) this.selection.clear();
      this.selection.add(hit.i);
    } else if (hit.type === "key" && e.shiftKey) {
      this.selection.delete(hit.i);
      return this.render();
    }
    const entry = this.entry(this.active);
    // A key's drag needs the data only; a handle's and a speed's, the handles as found.
    const resolved = this.speed || hit.type === "handle" ? entry.resolved : null;
    const a = this.axes(this.active);
    this.gesture = { ...hit, sx, sy, data: entry.data, resolved, axes: a, name: this.active };
    store.beginDrag();
    this.render();
  }

  move(e) {
    const g = this.gesture;
    const [sx, sy] = this.local(e);
    if (this.box) {
      Object.assign(this.box, { x1: sx, y1: sy });
      return;
    }
    if (!g) return;
    if (g.type === "pan") {
      const { w, h } = this.size;
      const dt = ((sx - g.sx) / (w - M.left - M.right)) * (g.time[1] - g.time[0]);
      const dv = ((sy - g.sy) / (h - M.top - M.bottom)) * (g.values[1] - g.values[0]);
      this.time = [g.time[0] - dt, g.time[1] - dt];
      this.ranges.set(this.speed ? "speed" : this.active, [g.values[0] + dv, g.values[1] + dv]);
      return;
    }
    // A click is not a drag: nothing changes (nor becomes a track) until the pointer moves.
    if (!g.moved && Math.hypot(sx - g.sx, sy - g.sy) < 2) return;
    g.moved = true;
    const a = g.axes;
    const { store } = this;
    let next;
    if (this.speed) {
      // Dragging a side's speed sets the timing's slope there (both sides unless broken).
      const len = store.animation.pathLength;
      const slope = Math.max(a.v(sy), 0) / len;
      const r = g.resolved[g.i];
      const broken = e.altKey || Math.abs(r.in[1] / r.in[0] - r.out[1] / r.out[0]) > 1e-9 * Math.abs(slope || 1);
      next = tracks.setSlopes(g.data, g.resolved, g.i, !broken || g.side === "in" ? slope : null, !broken || g.side === "out" ? slope : null);
    } else if (g.type === "key") {
      next = tracks.moveKeys(g.data, [...this.selection], a.t(sx) - a.t(g.sx), a.v(sy) - a.v(g.sy), [0, store.scene.duration]);
    } else {
      const k = g.data.keys[g.i];
      next = tracks.setHandle(g.data, g.resolved, g.i, g.side, [a.t(sx) - k.time, a.v(sy) - k.value], e.altKey);
    }
    store.drag(tracks.withTrack(store.scene, g.name, next));
  }

  up() {
    if (this.box) {
      const b = this.box;
      this.box = null;
      const [x0, x1] = [Math.min(b.x0, b.x1), Math.max(b.x0, b.x1)];
      const [y0, y1] = [Math.min(b.y0, b.y1), Math.max(b.y0, b.y1)];
      if (!b.add) this.selection.clear();
      try {
        for (const p of this.points().keys) if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) this.selection.add(p.i);
      } catch (err) {
        this.store.emit("error", err);
      }
      return this.render();
    }
    const g = this.gesture;
    this.gesture = null;
    if (!g || g.type === "pan") return;
    this.editing = true; // the drag's end is the graph's own edit: its selection stays
    try {
      this.store.endDrag();
    } finally {
      this.editing = false;
    }
    if (this.speed) this.ranges.delete("speed"); // the speed's axis fits the new timing
  }

  /** A double-click on the curve's time adds a key there, on the curve (the shape kept). */
  addAt(e) {
    if (this.speed) return;
    const [sx, sy] = this.local(e);
    const name = this.active;
    if (this.hit(sx, sy)) return; // on a key or a handle: the double-click selected it
    this.apply("Add key", (d) => {
      const a = this.axes(name);
      const time = a.t(sx);
      const value = this.entry(name).track.valueAt(time);
      // Within a pixel's reach of a key in time: that key, not a new one beside it.
      if (d.keys.some((k) => Math.abs(a.x(k.time) - sx) < HIT)) throw new Error("a key is already at that time");
      const { index, data } = tracks.insertKey(d, time, value);
      if (index < 0) throw new Error("a key is already at that time");
      this.selection = new Set([index]);
      return data;
    });
  }

  key(e) {
    const name = this.active;
    if (e.key === "Escape" && this.gesture && this.gesture.type !== "pan") {
      // Escape calls the drag off: the track as it was before it, nothing recorded.
      this.gesture = null;
      this.store.cancelDrag();
      return e.preventDefault();
    }
    if (this.gesture || this.box) return e.preventDefault(); // the gesture first
    if (e.key === "Delete" || e.key === "Backspace") {
      this.deleteSelected();
    } else if (e.key === "Escape") {
      this.selection.clear();
      this.render();
    } else if (e.key.toLowerCase() === "a" && !e.ctrlKey && !e.metaKey) {
      this.selection = new Set(this.entry(name).data.keys.map((_, i) => i));
      this.render();
    } else return;
    e.preventDefault();
  }

  /** The selected keys removed, one undoable edit; refused (and said) when that would leave
   *  the track fewer keys than it keeps. */
  deleteSelected() {
    const name = this.active;
    if (!this.selection.size || this.gesture) return;
    const least = tracks.leastKeys(name);
    this.apply("Delete keys", (d) => {
      const next = tracks.deleteKeys(d, [...this.selection], least);
      if (!next) throw new Error(`the ${tracks.channelOf(name).label} track keeps at least ${least} key${least > 1 ? "s" : ""}; select fewer`);
      this.selection.clear();
      return next;
    });
  }

  /** Ctrl+wheel zooms time about the pointer (with Shift: the values), as the stage's does. */
  wheel(e) {
    if (!e.ctrlKey && !e.metaKey) return;
    e.preventDefault();
    const [sx, sy] = this.local(e);
    // Shift+wheel arrives as a horizontal scroll in some browsers: either delta zooms.
    const f = Math.exp(Math.max(-1, Math.min(1, (e.deltaY || e.deltaX) / 300)));
    if (e.shiftKey) {
      const a = this.axes(this.active);
      const v = a.v(sy);
      // From a millionth to a million times the channel's least span.
      const least = this.speed ? 1 : tracks.channelOf(this.active).span;
      const g = Math.min(Math.max(f, (1e-6 * least) / (a.v1 - a.v0)), (1e6 * least) / (a.v1 - a.v0));
      this.ranges.set(this.speed ? "speed" : this.active, [v + (a.v0 - v) * g, v + (a.v1 - v) * g]);
    } else {
      const [t0, t1] = this.timeSpan();
      const t = this.axes(this.active).t(sx);
      const span = Math.min(Math.max((t1 - t0) * f, 1e-3), 1e6);
      const k = (t - t0) / (t1 - t0);
      this.time = [t - k * span, t - k * span + span];
    }
  }

  // --- the panel's controls -------------------------------------------------------------

  /** The toolbar: the track buttons, and the selection's interpolation and handle mode. */
  render() {
    const { els, store } = this;
    const names = this.names();
    if (!names.includes(this.active)) {
      this.active = "timing";
      this.selection.clear();
    }
    const box = els.channels;
    const want = names.join("|");
    if (box.dataset.names !== want) {
      box.dataset.names = want;
      box.replaceChildren(...names.map((name) => {
        const b = document.createElement("button");
        b.type = "button";
        b.dataset.channel = name;
        const swatch = document.createElement("span");
        swatch.className = "swatch";
        swatch.style.background = this.colorOf(name);
        b.append(swatch, tracks.channelOf(name).label);
        b.addEventListener("click", () => this.activate(name));
        return b;
      }));
    }
    for (const b of box.children) {
      b.setAttribute("aria-pressed", String(b.dataset.channel === this.active));
      b.classList.toggle("own", !!tracks.ownTrack(store.scene, b.dataset.channel));
    }
    let e = null;
    try {
      e = this.entry(this.active);
    } catch (err) {
      // The core's message names its field (timing: …), a channel's its keys.
      els.readout.textContent = err.message.startsWith(`${this.active}:`) ? err.message : `${tracks.channelOf(this.active).label}: ${err.message}`;
    }
    if (!e) return;
    for (const i of this.selection) if (i >= e.data.keys.length) this.selection.delete(i);
    const chosen = this.keysToChange(e.data).map((i) => e.data.keys[i]);
    const same = (f) => (chosen.every((k) => f(k) === f(chosen[0])) ? f(chosen[0]) : "");
    const interpolation = same((k) => JSON.stringify(interpolationOf(k, e.data)));
    // Keys of different interpolations (or handle modes) show "(mixed)".
    choose(els.interpolation, interpolation, interpolation ? `ease: ${interpolation}` : "(mixed)");
    const mode = same((k) => k.handles ?? e.data.handles ?? "auto-clamped");
    choose(els.handles, mode, "(mixed)");
    els.tcb.hidden = mode !== "tcb";
    if (mode === "tcb") for (const f of ["tension", "continuity", "bias"]) els[f].value = String(same((k) => k[f] ?? 0) || 0);
    const [only] = this.selection;
    const bezierAround = only > 0 && only < e.data.keys.length - 1 &&
      interpolationName(e.data.keys[only - 1], e.data) === "bezier" && interpolationName(e.data.keys[only], e.data) === "bezier";
    els.match.disabled = !(this.active === "timing" && this.selection.size === 1 && bezierAround);
    els.match.title = "The same speed on both sides of the selected timing key (between two Bézier stretches)";
    els.remove.disabled = !e.own;
    els.delete.disabled = !this.selection.size;
    els.remove.textContent = this.active === "timing" ? "Use speed and ease" : this.active === "rotation" || this.active === "scale" ? "Use the keys' values" : "Remove track";
    const c = tracks.channelOf(this.active);
    // What each compared handle mode gives: its largest overshoot and its weakest continuity
    // at an inner key (the core's overshoot() and continuity()).
    const comparing = els.compare.checked && !this.speed;
    els.legend.hidden = !comparing;
    if (comparing) {
      const unit = c.unit.startsWith("%") ? "%" : c.unit;
      els.legend.textContent = e.compare.map((g, k) =>
        `${g.mode} ${DASH_NAMES[k]}: overshoot ${g.overshoot > 0 ? `${(g.overshoot * c.factor).toPrecision(2)}${unit}` : "none"}, ${g.weakest} at its weakest key`).join(" · ");
    }
    const made = this.active === "timing" && !e.own && store.scene.speed === "keyed"
      ? " (dashed: as it plays now; solid: the track its joints' keys make, which the first edit makes the scene's own)"
      : " (as it plays now: the first edit makes it a track of its own)";
    const where = `${c.label}${e.own ? "" : made}`;
    const n = e.data.keys.length;
    if (this.selection.size === 1) {
      const k = e.data.keys[only];
      els.readout.textContent = `${where} — key ${only + 1} of ${n}: ${k.time.toFixed(3)} s, ${tracks.withUnit(k.value, this.active)}`;
    } else {
      els.readout.textContent = `${where} — ${n} key${n === 1 ? "" : "s"}, ${this.selection.size} selected`;
    }
  }

  // --- drawing --------------------------------------------------------------------------

  draw(colors) {
    const { els, store } = this;
    const s = setup(els.canvas);
    this.size = s;
    const { ctx, w, h } = s;
    const names = this.names();
    const a = this.axes(this.active);
    this.grid(ctx, a, colors);
    const count = Math.max(2, Math.min(2000, Math.round((w - M.left - M.right) / 2)));
    // Curves, keys and marks stay inside the plot (the axes' labels are outside it).
    ctx.save();
    ctx.beginPath();
    ctx.rect(M.left, M.top, w - M.left - M.right, h - M.top - M.bottom);
    ctx.clip();
    // The other tracks, faint, each on its own value range, with their keys.
    if (!this.speed) {
      for (const name of names) {
        if (name === this.active) continue;
        try {
          this.curve(ctx, name, count, 0.35);
          const keys = this.points(name).keys;
          ctx.globalAlpha = 0.45;
          ctx.strokeStyle = this.colorOf(name);
          if (keys.length <= FAINT_KEYS) for (const k of keys) ctx.strokeRect(k.x - 3, k.y - 3, 6, 6);
          ctx.globalAlpha = 1;
        } catch {
          // a track the core cannot key now (a steps timing) is simply not drawn faint
        }
      }
    }
    if (this.speed) this.speedCurve(ctx, a, count);
    else {
      if (els.compare.checked) this.ghosts(ctx, a, count, colors);
      this.curve(ctx, this.active, count, 1);
      this.overshoot(ctx, a, colors);
    }
    this.keys(ctx, colors);
    ctx.restore();
    // The playhead, at the time within the cycle.
    ctx.strokeStyle = colors.fg;
    ctx.globalAlpha = 0.6;
    vertical(ctx, a.x(phase(store.scene, store.time)), h);
    ctx.globalAlpha = 1;
    if (this.box) {
      const b = this.box;
      ctx.strokeStyle = colors.select;
      ctx.setLineDash([4, 3]);
      ctx.strokeRect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
      ctx.setLineDash([]);
    }
  }

  /** Axes with ticks: seconds below, the active track's unit on the left. */
  grid(ctx, a, colors) {
    const { w, h } = this.size;
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillStyle = colors.fg;
    ctx.strokeStyle = colors.fg;
    ctx.lineWidth = 1;
    const ts = tickStep(a.t1 - a.t0, Math.max(2, (w - M.left) / 80));
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (let t = Math.ceil(a.t0 / ts) * ts; t <= a.t1; t += ts) {
      ctx.globalAlpha = 0.12;
      vertical(ctx, a.x(t), h);
      ctx.globalAlpha = 0.75;
      const text = `${label(t, ts)} s`;
      const half = ctx.measureText(text).width / 2;
      ctx.fillText(text, Math.min(Math.max(a.x(t), half + 2), w - half - 2), h - M.bottom + 4);
    }
    const c = this.speed ? { unit: "px/s", factor: 1 } : tracks.channelOf(this.active);
    const vs = tickStep((a.v1 - a.v0) * c.factor, Math.max(2, (h - M.bottom) / 40)) / c.factor;
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (let v = Math.ceil(a.v0 / vs) * vs; v <= a.v1; v += vs) {
      const y = a.y(v);
      ctx.globalAlpha = 0.12;
      ctx.beginPath();
      ctx.moveTo(M.left, y);
      ctx.lineTo(w - M.right, y);
      ctx.stroke();
      ctx.globalAlpha = 0.75;
      const unit = c.unit.startsWith("%") ? "%" : c.unit === "°" ? "°" : "";
      const text = `${label(v * c.factor, vs * c.factor)}${unit}`;
      // Too wide for the margin (zoomed far in or out): written inside the plot instead.
      const wide = ctx.measureText(text).width > M.left - 6;
      ctx.textAlign = wide ? "left" : "right";
      ctx.fillText(text, wide ? M.left + 3 : M.left - 4, y);
    }
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.globalAlpha = 0.75;
    ctx.fillText(this.speed ? "speed (px/s)" : `${c.label} (${c.unit || "value"})`, M.left + 4, M.top);
    // The cycle's ends.
    ctx.globalAlpha = 0.35;
    for (const t of [0, this.store.scene.duration]) vertical(ctx, a.x(t), h);
    ctx.globalAlpha = 1;
  }

  /** Track `name` over the time shown, from the core's samples (the timing one the scene
   *  does not have: the motion's own progress). */
  curve(ctx, name, count, alpha) {
    const a = this.axes(name);
    const { track, own } = this.entry(name);
    const { store } = this;
    const values = track.sample(a.t0, a.t1, count);
    if (name === "timing" && !own && alpha === 1) {
      // The timing as it plays now, dashed, under the track its keys make (solid), where the
      // two differ (keyed speed between joints): the first edit plays the solid one.
      const len = store.animation.pathLength || 1;
      const d = store.scene.duration;
      ctx.beginPath();
      for (let i = 0; i < count; i++) {
        const t = a.t0 + ((a.t1 - a.t0) * i) / (count - 1);
        // (the cycle's end itself, not the next cycle's start a repeat would give)
        const y = a.y(store.animation.distanceAt(Math.min(Math.max(t, 0), d * (1 - 1e-12))) / len);
        i ? ctx.lineTo(a.x(t), Math.max(-1e4, Math.min(1e4, y))) : ctx.moveTo(a.x(t), y);
      }
      ctx.strokeStyle = this.colorOf(name);
      ctx.globalAlpha = 0.6;
      ctx.setLineDash([5, 4]);
      ctx.lineWidth = 1.5;
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    }
    ctx.beginPath();
    for (let i = 0; i < count; i++) {
      const x = a.x(a.t0 + ((a.t1 - a.t0) * i) / (count - 1));
      const y = Math.max(-1e4, Math.min(1e4, a.y(values[i])));
      i ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
    }
    ctx.strokeStyle = this.colorOf(name);
    ctx.globalAlpha = alpha;
    ctx.lineWidth = alpha === 1 ? 2 : 1.2;
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  /** The active track's keys with every key's handles auto-clamped, monotone and TCB (0,
   *  0, 0), dashed (their legend: `render`). */
  ghosts(ctx, a, count, colors) {
    this.entry(this.active).compare.forEach((g) => {
      const values = g.track.sample(a.t0, a.t1, count);
      ctx.beginPath();
      for (let i = 0; i < count; i++) {
        const x = a.x(a.t0 + ((a.t1 - a.t0) * i) / (count - 1));
        const y = Math.max(-1e4, Math.min(1e4, a.y(values[i])));
        i ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
      }
      ctx.setLineDash(g.dash);
      ctx.strokeStyle = colors.fg;
      ctx.globalAlpha = 0.55;
      ctx.lineWidth = 1.3;
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    });
  }

  /** The path's speed against time (the animation's own), for the speed graph. */
  speedCurve(ctx, a, count) {
    const an = this.store.animation;
    ctx.beginPath();
    for (let i = 0; i < count; i++) {
      const t = a.t0 + ((a.t1 - a.t0) * i) / (count - 1);
      const y = Math.max(-1e4, Math.min(1e4, a.y(an.speedAt(t))));
      i ? ctx.lineTo(a.x(t), y) : ctx.moveTo(a.x(t), y);
    }
    ctx.strokeStyle = COLORS.timing;
    ctx.lineWidth = 2;
    ctx.stroke();
  }

  /** Where a stretch leaves its keys' values (the core's `overshoot()`), marked with the
   *  amount at its extreme. */
  overshoot(ctx, a, colors) {
    const { data, overshoot: list } = this.entry(this.active);
    const c = tracks.channelOf(this.active);
    const [v0, v1] = this.valueSpan(this.active);
    const tiny = OVERSHOOT_SHOWN * (v1 - v0);
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillStyle = colors.key;
    ctx.strokeStyle = colors.key;
    ctx.textAlign = "center";
    list.forEach((o, i) => {
      const [p, q] = [data.keys[i], data.keys[i + 1]];
      if (!q) return;
      for (const [amount, up] of [[o.above, true], [o.below, false]]) {
        if (!(amount > tiny)) continue;
        const edge = up ? Math.max(p.value, q.value) + amount : Math.min(p.value, q.value) - amount;
        const [x0, x1] = [a.x(p.time), a.x(q.time)];
        const y = a.y(edge);
        ctx.setLineDash([3, 3]);
        ctx.beginPath();
        ctx.moveTo(x0, y);
        ctx.lineTo(x1, y);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.textBaseline = up ? "bottom" : "top";
        ctx.fillText(`overshoot ${(amount * c.factor).toPrecision(2)}${c.unit.startsWith("%") ? "%" : c.unit}`, (x0 + x1) / 2, y + (up ? -2 : 2));
      }
    });
    ctx.textAlign = "left";
  }

  keys(ctx, colors) {
    const { keys, handles } = this.points();
    const own = this.entry(this.active).own;
    const color = this.speed ? COLORS.timing : this.colorOf(this.active);
    const byIndex = new Map(keys.map((k) => [k.i, k]));
    for (const hd of handles) {
      const k = byIndex.get(hd.i);
      ctx.strokeStyle = colors.handle;
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(k.x, k.y);
      ctx.lineTo(hd.x, hd.y);
      ctx.stroke();
      ctx.fillStyle = colors.handle;
      ctx.beginPath();
      ctx.arc(hd.x, hd.y, 3.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    for (const k of keys) {
      const selected = this.selection.has(k.i);
      ctx.beginPath();
      ctx.rect(k.x - 4.5, k.y - 4.5, 9, 9);
      ctx.fillStyle = selected ? colors.select : own ? color : colors.bg;
      ctx.strokeStyle = selected ? colors.select : color;
      ctx.lineWidth = 1.5;
      ctx.fill();
      ctx.stroke();
    }
  }
}

/** The handle modes compared side by side, each with its dash. */
const COMPARED = [["auto-clamped", [7, 4]], ["monotone", [2, 3]], ["tcb", [9, 3, 2, 3]]];
const DASH_NAMES = ["(long dashes)", "(dots)", "(dash-dot)"];
/** Continuity classes from the weakest. */
const CLASSES = ["none", "C0", "G1", "C1", "C2"];

/**
 * `data`'s keys with every key's handles in each compared mode: the core Track, its largest
 * overshoot and its weakest continuity at an inner key.
 */
function compared(core, data) {
  return COMPARED.map(([mode, dash]) => {
    const keys = data.keys.map(({ time, value, interpolation = data.interpolation ?? "bezier" }) => ({ time, value, interpolation, handles: mode }));
    const track = new core.Track({ keys, before: data.before ?? "constant", after: data.after ?? "constant" });
    const overshoot = track.overshoot().reduce((m, o) => Math.max(m, o.above, o.below), 0);
    const inner = track.continuity().slice(1, -1).map((j) => CLASSES.indexOf(j.class));
    const weakest = CLASSES[inner.length ? Math.min(...inner) : 4];
    return { mode, dash, track, overshoot, weakest };
  });
}

/** A vertical line across the plot at x, in the current stroke. */
function vertical(ctx, x, h) {
  ctx.beginPath();
  ctx.moveTo(x, M.top);
  ctx.lineTo(x, h - M.bottom);
  ctx.stroke();
}

/** A key's interpolation as the select names it (a name, or an ease's data). */
function interpolationOf(k, data) {
  return k.interpolation ?? data.interpolation ?? "bezier";
}

function interpolationName(k, data) {
  const i = interpolationOf(k, data);
  return typeof i === "string" && tracks.INTERPOLATIONS.includes(i) ? i : "ease";
}

