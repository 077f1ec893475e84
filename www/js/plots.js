// Plots beside the stage, each on its own canvas with a cursor: the blending functions of
// the segment in focus (its own basis, with its G rows named), distance and speed against
// time, and the ease. Samples come from the core and are recomputed only when the scene,
// or the segment in focus, changes.
import { phase } from "./timeline.js";
import { canvasMessage } from "./view.js";
import { subscript } from "./draw.js";

const N = 120;
const BLEND_COLORS = ["#2458d6", "#c93a24", "#1f8a4c", "#d08a00"];

/** Size a canvas to its CSS box at the device's pixel ratio, cleared: `{ ctx, w, h }` in CSS px. */
export function setup(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  return { ctx, w, h };
}

/** Plot series (arrays of y over x ∈ [0, 1]) in a box with `lo..hi` on y, and a cursor at x. */
function plot({ ctx, w, h }, series, colors, lo, hi, cursor, fg) {
  const pad = 8;
  const X = (x) => pad + x * (w - 2 * pad);
  const Y = (y) => h - pad - ((y - lo) / (hi - lo || 1)) * (h - 2 * pad);
  ctx.strokeStyle = fg;
  ctx.globalAlpha = 0.25;
  ctx.strokeRect(pad, pad, w - 2 * pad, h - 2 * pad);
  ctx.globalAlpha = 1;
  series.forEach((ys, k) => {
    ctx.beginPath();
    ys.forEach((y, i) => {
      const x = X(i / (ys.length - 1));
      i ? ctx.lineTo(x, Y(y)) : ctx.moveTo(x, Y(y));
    });
    ctx.strokeStyle = colors[k % colors.length];
    ctx.lineWidth = 1.6;
    ctx.stroke();
  });
  ctx.beginPath();
  ctx.moveTo(X(cursor), pad);
  ctx.lineTo(X(cursor), h - pad);
  ctx.strokeStyle = fg;
  ctx.lineWidth = 1;
  ctx.stroke();
}

/** The names of the G rows, each in its curve's colour, and the axes' ends (t 0 and 1,
 *  weight 0 and 1). */
function legend({ ctx, w, h }, rows, colors, fg) {
  ctx.font = "11px system-ui, sans-serif";
  ctx.textBaseline = "top";
  let x = 14;
  rows.forEach((name, k) => {
    const label = subscript(name);
    ctx.fillStyle = colors[k];
    ctx.fillText(label, x, 11);
    x += ctx.measureText(label).width + 8;
  });
  ctx.fillStyle = fg;
  ctx.globalAlpha = 0.6;
  ctx.textBaseline = "bottom";
  ctx.fillText("t = 0", 10, h - 9);
  const end = "t = 1";
  ctx.fillText(end, w - 10 - ctx.measureText(end).width, h - 9);
  ctx.globalAlpha = 1;
}

export class Plots {
  constructor(store, els, focus) {
    this.store = store;
    this.els = els; // { blend, motion, ease }
    this.focus = focus; // () => { segment, t }: the segment whose blending functions are shown
    this.data = null;
    this.blendOf = null; // the basis (name and M) whose blending functions are sampled
  }

  /** Recompute the samples (after a change of the scene); a failure is shown in the plots. */
  update() {
    try {
      this.data = this.sample();
      this.error = null;
    } catch (e) {
      this.data = null;
      this.error = String(e?.message ?? e);
    }
  }

  /** The blending functions B(t) = T · M of `segment`, by its own basis, and its G rows. */
  blending(segment) {
    const curve = this.store.curve;
    const blend = [[], [], [], []];
    let rows = null;
    for (let i = 0; i <= N; i++) {
      const s = curve.segmentBasis(segment, i / N);
      rows ??= s.rows;
      for (let k = 0; k < 4; k++) blend[k].push(s.blend[k]);
    }
    // The rows the basis uses (linear's two), with their curves.
    const used = rows.map((r, k) => (r === "0" ? -1 : k)).filter((k) => k >= 0);
    const kept = used.map((k) => blend[k]);
    const range = [Math.min(0, ...kept.flat()), Math.max(1, ...kept.flat())];
    return { blend: kept, blendRows: used.map((k) => rows[k]), blendRange: range };
  }

  sample() {
    const { store } = this;
    const core = store.core;
    const a = store.animation;
    const d = a.duration;
    const length = a.pathLength || 1;
    const dist = [], speed = [];
    for (let i = 0; i <= N; i++) {
      const t = (d * i) / N * (1 - 1e-12);
      dist.push(a.distanceAt(t) / length);
      speed.push(a.speedAt(t));
    }
    const vmax = Math.max(1e-9, ...speed);
    const ease = [...core.sampleEase(store.scene.ease, N + 1)];
    // Each plot's vertical range: [0, 1] widened to whatever its curves overshoot.
    const range = (...ys) => [Math.min(0, ...ys), Math.max(1, ...ys)];
    this.blendOf = null;
    return {
      dist, ease,
      speed: speed.map((v) => v / vmax),
      motionRange: range(...dist),
      easeRange: range(...ease),
    };
  }

  /** Draw each plot through `part(name, f)`, so that one failing leaves the others drawn. */
  draw(colors, part = (name, f) => f()) {
    if (!this.data && !this.error) this.update();
    const { store, els, data } = this;
    const each = (name, canvas, f) => {
      const message = part(name, () => {
        if (this.error) throw new Error(this.error);
        f();
      });
      if (message) canvasMessage(canvas, message, colors.key);
    };
    const d = store.scene.duration;
    const p = phase(store.scene, store.time) / d;
    each("blending functions plot", els.blend, () => {
      // The segment in focus (under the pointer, else the object's), its cursor at its t.
      // B(t) = T · M depends on M alone: sampled again only when the basis in focus changes.
      const { segment, t } = this.focus();
      const m = store.curve.segmentBasis(segment, 0);
      const key = m.basis + JSON.stringify(m.matrix);
      if (this.blendOf !== key) {
        Object.assign(data, this.blending(segment));
        this.blendOf = key;
      }
      const box = setup(els.blend);
      plot(box, data.blend, BLEND_COLORS, ...data.blendRange, t, colors.fg);
      legend(box, data.blendRows, BLEND_COLORS, colors.fg);
    });
    each("motion plot", els.motion, () =>
      plot(setup(els.motion), [data.dist, data.speed], [colors.curve, colors.key], ...data.motionRange, p, colors.fg));
    each("ease plot", els.ease, () => plot(setup(els.ease), [data.ease], [colors.object], ...data.easeRange, p, colors.fg));
  }
}
