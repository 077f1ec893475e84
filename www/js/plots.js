// Plots beside the stage, each on its own canvas with a cursor: the blending functions of
// the current basis, distance and speed against time, and the ease. Samples come from the
// core and are recomputed only when the scene changes.
import { phase } from "./timeline.js";
import { canvasMessage } from "./view.js";

const BASIS_OF = { linear: "linear", hermite: "hermite", bezier: "bezier", bspline: "bspline", "catmull-rom": "catmull-rom", natural: "hermite" };
const N = 120;

function setup(canvas) {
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

export class Plots {
  constructor(store, els) {
    this.store = store;
    this.els = els; // { blend, motion, ease }
    this.data = null;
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

  sample() {
    const { store } = this;
    const core = store.core;
    const kind = BASIS_OF[store.scene.kind];
    const blend = [[], [], [], []];
    for (let i = 0; i <= N; i++) {
      const w = core.blend(kind, i / N);
      for (let k = 0; k < 4; k++) blend[k].push(w[k]);
    }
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
    return {
      blend, dist, ease,
      speed: speed.map((v) => v / vmax),
      blendRange: range(...blend.flat()),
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
      // The cursor of the blending functions is the object's local t in its segment.
      const u = store.animation.uAt(store.time);
      const m = store.curve.segmentCount;
      const lt = Math.min(u * m - Math.min(Math.floor(u * m), m - 1), 1);
      plot(setup(els.blend), data.blend, ["#2458d6", "#c93a24", "#1f8a4c", "#d08a00"], ...data.blendRange, lt, colors.fg);
    });
    each("motion plot", els.motion, () =>
      plot(setup(els.motion), [data.dist, data.speed], [colors.curve, colors.key], ...data.motionRange, p, colors.fg));
    each("ease plot", els.ease, () => plot(setup(els.ease), [data.ease], [colors.object], ...data.easeRange, p, colors.fg));
  }
}
