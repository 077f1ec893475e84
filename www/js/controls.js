// The panel: form controls bound to the scene. Each change is one undoable edit.
import { withKind, withClosed } from "./scene.js";
import { withDuration, setAngle, setScale, moveKey, setJoint } from "./edits.js";
import { WORLD, isOnBoard } from "./view.js";

/** The ranges of the number fields (as the fields' min and max state them). */
const DURATION = { min: 0.1, max: 3600 };
const SCALE = { min: 0.1, max: 10 };
const ANGLE = { min: -36000, max: 36000 };
/** A typed position is on the board, as a dragged or added key is. */
const BOARD_X = { min: 0, max: WORLD.width };
const BOARD_Y = { min: 0, max: WORLD.height };
/** The Tension slider's range and step (its min, max and step). */
const TENSION = { min: -1, max: 1, perStep: 20 };

/** A number as a note shows it: 1e8 and 1e-5 rather than 100000000 and 0.00001. */
const shown = (v) => (v !== 0 && (Math.abs(v) >= 1e6 || Math.abs(v) < 1e-3) ? v.toExponential().replace("e+", "e") : String(v));
const clamp = (v, { min, max }) => Math.min(Math.max(v, min), max);

/**
 * A scene read from outside (a file, a link, the saved entry, the recovery slot) with every
 * value a field of the panel shows brought into that field's range, as the field itself
 * clamps what is typed (the core accepts more: durations of 1e-6–1e9 s, any scale). `notes`
 * says what was changed, naming the field and its rule; key times scale with the duration.
 */
export function fitFields(scene) {
  const notes = [];
  let s = scene;
  // Only Catmull-Rom has a Tension slider (other kinds keep the value unused).
  const t = clamp(Math.round(s.tension * TENSION.perStep) / TENSION.perStep, TENSION);
  if (t !== s.tension && s.kind === "catmull-rom") {
    notes.push(`Tension: ${shown(s.tension)} is not one of the Tension slider's steps of ${1 / TENSION.perStep} from ${TENSION.min} to ${TENSION.max}; set to ${t}`);
    s = { ...s, tension: t };
  }
  const d = clamp(s.duration, DURATION);
  if (d !== s.duration) {
    notes.push(`duration: ${shown(s.duration)} s is outside the Duration field's ${DURATION.min}–${DURATION.max} s; set to ${d} s`);
    s = withDuration(s, d);
  }
  const fit = (label, range, unit, value, set) => {
    const bad = s.keys.filter((k) => value(k) !== clamp(value(k), range)).length;
    if (!bad) return;
    const span = range.min === -range.max ? `±${range.max}` : `${range.min}–${range.max}`;
    notes.push(`${label}: ${bad} key${bad === 1 ? "" : "s"} outside the ${label} field's ${span}${unit}; set to the nearer end`);
    s = { ...s, keys: s.keys.map((k) => set(k, clamp(value(k), range))) };
  };
  // Keys beyond the board are kept (moving them would change the scene), but said; the stage
  // zooms to fit such a scene (zoom.js), else it would open to an empty board.
  const off = s.keys.filter((k) => !isOnBoard(k));
  if (off.length) {
    const [x, y] = [off[0].x, off[0].y].map(shown);
    const all = off.length === s.keys.length
      ? `none of the ${s.keys.length} keys is`
      : `${off.length} of ${s.keys.length} keys ${off.length === 1 ? "is" : "are"} not`;
    notes.push(`Keys: ${all} on the board (0–${WORLD.width} × 0–${WORLD.height}) (one is at ${x}, ${y}); they are kept as they are, and the stage zooms to fit the scene (Board shows the board again)`);
  }
  fit("Scale", SCALE, "", (k) => k.scale, (k, v) => ({ ...k, scale: v }));
  const deg = (k) => (k.angle * 180) / Math.PI;
  fit("Angle", ANGLE, "°", deg, (k, v) => (v === deg(k) ? k : { ...k, angle: (v * Math.PI) / 180 }));
  return { scene: s, notes };
}

/** Eases offered besides the named ones: one of each object form. */
const EASE_PRESETS = [
  ["accelerate 30 % / decelerate 30 %", { accelerate: 0.3, decelerate: 0.3 }],
  ["sine ease-in / cruise / ease-out", { sineCruise: [0.2, 0.8] }],
  ["CSS ease", { cubicBezier: [0.25, 0.1, 0.25, 1] }],
  ["CSS ease-in-out", { cubicBezier: [0.42, 0, 0.58, 1] }],
  ["steps(6)", { steps: 6 }],
];

/** Draw an ease's graph over τ ∈ [0, 1], from the core's samples. */
export function drawEase(canvas, core, ease, color) {
  const ctx = canvas.getContext("2d");
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || canvas.width;
  const h = canvas.clientHeight || canvas.height;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  const v = core.sampleEase(ease, 64);
  const pad = 6;
  const y = (e) => h - pad - (h - 2 * pad) * e * 0.8 - (h - 2 * pad) * 0.1;
  ctx.beginPath();
  for (let i = 0; i < v.length; i++) {
    const x = pad + ((w - 2 * pad) * i) / (v.length - 1);
    i ? ctx.lineTo(x, y(v[i])) : ctx.moveTo(x, y(v[i]));
  }
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.5;
  ctx.stroke();
}

export class Controls {
  constructor(store, $) {
    this.store = store;
    this.$ = $;
    const core = store.core;
    this.eases = [...core.easeNames().map((n) => [n, n]), ...EASE_PRESETS];
    for (const [label, ease] of this.eases) {
      const o = document.createElement("option");
      o.value = JSON.stringify(ease);
      o.textContent = label;
      $("ease").append(o);
    }
    this.gallery();
    /** One undoable edit from a control named `label`; one the core rejects is reported. */
    const edit = (label, f) => {
      let next;
      this.note = null;
      try {
        next = f(store.scene);
      } catch (e) {
        return store.emit("error", new Error(`${label}: ${e.message}`));
      }
      if (JSON.stringify(next) === JSON.stringify(store.scene)) this.render();
      else if (!store.commit(next)) return this.render();
      if (this.note) store.emit("notice", this.note);
    };
    const on = (id, event, label, f) => $(id).addEventListener(event, (e) => edit(label, (s) => f(s, e.target)));
    on("kind", "change", "Kind", (s, el) => withKind(s, el.value, core));
    on("closed", "change", "Closed loop", (s, el) => withClosed(s, el.checked, core));
    on("alpha", "change", "Knots", (s, el) => ({ ...s, alpha: Number(el.value) }));
    $("tension").addEventListener("input", (e) => {
      if (store.dragStart === null) store.beginDrag();
      store.drag({ ...store.scene, tension: Number(e.target.value) });
    });
    $("tension").addEventListener("change", () => store.endDrag());
    on("clamped", "change", "Clamped ends", (s, el) => ({ ...s, clamped: el.checked, keyTimes: null }));
    on("duration", "change", "Duration", (s, el) => withDuration(s, this.number(el, "Duration", DURATION, " s")));
    on("speed", "change", "Speed", (s, el) => ({ ...s, speed: el.value }));
    on("ease", "change", "Ease", (s, el) => ({ ...s, ease: JSON.parse(el.value) }));
    on("loop", "change", "Loop", (s, el) => ({ ...s, loop: el.value }));
    on("orient", "change", "Orient", (s, el) => ({ ...s, orient: el.checked ? "path" : "fixed" }));
    const key = (f) => (s, el) => {
      if (store.selected < 0) throw new Error("select a key first");
      return f(s, store.selected, el);
    };
    on("key-angle", "change", "Angle", key((s, i, el) =>
      setAngle(s, i, (this.number(el, "Angle", ANGLE, "°") * Math.PI) / 180)));
    on("key-joint", "change", "Handles at this key", key((s, i, el) => setJoint(s, i, el.value)));
    on("key-scale", "change", "Scale", key((s, i, el) => setScale(s, i, this.number(el, "Scale", SCALE, ""))));
    on("key-x", "change", "X", key((s, i, el) => moveKey(s, i, this.number(el, "X", BOARD_X, " px"), s.keys[i].y)));
    on("key-y", "change", "Y", key((s, i, el) => moveKey(s, i, s.keys[i].x, this.number(el, "Y", BOARD_Y, " px"))));
  }

  /**
   * The number a field holds, clamped to `[min, max]` with a note that says so; a field that
   * holds no number throws (the edit is refused and the field shows the value in force).
   */
  number(el, label, { min, max }, unit) {
    const v = el.value.trim() === "" ? NaN : Number(el.value);
    if (!Number.isFinite(v)) throw new Error(`must be a number from ${min} to ${max}${unit}`);
    const c = Math.min(Math.max(v, min), max);
    if (c !== v) this.note = `${label}: must be between ${min} and ${max}${unit}; set to ${c}${unit}.`;
    return c;
  }

  /** A small preview of every ease, each a button that picks it. */
  gallery() {
    const { store, $ } = this;
    const box = $("ease-gallery");
    const color = getComputedStyle(document.documentElement).getPropertyValue("--curve").trim();
    for (const [label, ease] of this.eases) {
      const b = document.createElement("button");
      b.type = "button";
      b.dataset.ease = JSON.stringify(ease);
      b.setAttribute("aria-label", `ease ${label}`);
      const c = document.createElement("canvas");
      c.width = 56;
      c.height = 40;
      const span = document.createElement("span");
      span.textContent = label.length > 14 ? label.slice(0, 13) + "…" : label;
      b.append(c, span);
      // With timing keys selected in the graph, the ease goes to their stretches.
      b.addEventListener("click", () => this.easeTarget?.(ease) || store.commit({ ...store.scene, ease }));
      box.append(b);
      requestAnimationFrame(() => drawEase(c, store.core, ease, color));
    }
  }

  /** Show the scene's values. */
  render() {
    const { store, $ } = this;
    const s = store.scene;
    $("kind").value = s.kind;
    $("closed").checked = s.closed;
    choose($("alpha"), String(s.alpha), `custom (${s.alpha})`);
    $("tension").value = String(s.tension);
    $("tension-value").textContent = s.tension.toFixed(2);
    $("clamped").checked = s.clamped;
    for (const el of document.querySelectorAll("[data-for]")) el.hidden = el.dataset.for !== s.kind;
    $("duration").value = String(s.duration);
    $("speed").value = s.speed;
    const ease = JSON.stringify(s.ease);
    choose($("ease"), ease, `custom ${ease}`);
    for (const b of $("ease-gallery").children) b.setAttribute("aria-pressed", String(b.dataset.ease === ease));
    // Drawn again only when the ease (or the colour scheme) changes: reading the CSS and
    // resizing a canvas at every step of a drag costs a style recalculation each.
    const previewed = `${ease} ${matchMedia("(prefers-color-scheme: dark)").matches}`;
    if (this.previewed !== previewed) {
      this.previewed = previewed;
      const color = getComputedStyle(document.documentElement).getPropertyValue("--curve").trim();
      drawEase($("ease-preview"), store.core, s.ease, color);
    }
    $("ease-css").value = store.animation.easeCss();
    // A track in place of a field: the field shows it is not in force.
    const timed = !!s.tracks?.timing;
    for (const id of ["speed", "ease"]) {
      $(id).disabled = timed;
      $(id).title = timed ? "The timing is a track (the graph editor's): its Use speed and ease button brings these back" : "";
    }
    $("loop").value = s.loop;
    $("orient").checked = s.orient === "path";
    const i = store.selected;
    $("key-fields").disabled = i < 0;
    for (const [id, name] of [["key-angle", "rotation"], ["key-scale", "scale"]]) {
      $(id).disabled = !!s.tracks?.[name];
      $(id).placeholder = s.tracks?.[name] ? `a ${name} track: in the graph` : "";
    }
    if (i >= 0) {
      // A track keys it in time instead: the field is blank, not the key's unused value.
      $("key-angle").value = s.tracks?.rotation ? "" : ((s.keys[i].angle * 180) / Math.PI).toFixed(1);
      $("key-scale").value = s.tracks?.scale ? "" : String(s.keys[i].scale);
      $("key-joint").value = s.keys[i].joint ?? "free";
      $("key-x").value = String(Number(s.keys[i].x.toFixed(2)));
      $("key-y").value = String(Number(s.keys[i].y.toFixed(2)));
    }
    $("undo").disabled = !store.history.past.length;
    $("redo").disabled = !store.history.future.length;
    $("title").textContent = s.title; // text, never markup
  }
}

/** Show `value` in a select: a value it does not offer is added as an option, `label`. */
export function choose(select, value, label) {
  if (![...select.options].some((o) => o.value === value)) {
    const o = document.createElement("option");
    o.value = value;
    o.textContent = label;
    select.append(o);
  }
  select.value = value;
}
