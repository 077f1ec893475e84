// The 3D view: the scene's keys lifted into 3D (each given a z), drawn in perspective on a
// 2D canvas, orbited by dragging. Three copies side by side carry the same quaternion keys,
// interpolated by slerp, by the smooth quaternion spline (squad), and naively (lerp of the
// components as given, which flips where a key comes in the other hemisphere).
import { canvasMessage } from "./view.js";

const MODES = [
  ["slerp", "slerp (C0)"],
  ["squad", "quaternion spline (C1)"],
  ["naive", "naive lerp: the twist"],
];

export class View3D {
  constructor(store, canvas) {
    this.store = store;
    this.canvas = canvas;
    this.yaw = 0.6;
    this.pitch = 0.45;
    this.built = null;
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY, yaw: this.yaw, pitch: this.pitch };
      canvas.setPointerCapture?.(e.pointerId);
    });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      this.yaw = drag.yaw + (e.clientX - drag.x) * 0.01;
      this.pitch = Math.max(-1.4, Math.min(1.4, drag.pitch + (e.clientY - drag.y) * 0.01));
    });
    const up = () => (drag = null);
    canvas.addEventListener("pointerup", up);
    canvas.addEventListener("pointercancel", up);
  }

  /** The 3D path, its animation and its quaternion keys, from the scene (after a change);
   *  a failure is kept and shown where the view draws. */
  update() {
    this.free();
    try {
      this.build();
      this.error = null;
    } catch (e) {
      this.free();
      this.error = String(e?.message ?? e);
    }
  }

  build() {
    const { store } = this;
    const core = store.core;
    const s = store.scene;
    const points = s.keys.map((k, i) => [k.x - 480, k.y - 300, 140 * Math.sin(1.7 * i)]);
    // Two keys close into a lens as a Bézier, but the lifted path is a spline through keys.
    const closed = s.closed && s.keys.length >= 3;
    const path = { kind: "catmull-rom", alpha: 0.5, points, closed };
    const curve = new core.Curve(path);
    this.built = { curve, animation: { free() {} } }; // freed if what follows throws
    const animation = new core.Animation({ path, duration: s.duration, loop: "repeat", speed: s.speed, ease: s.ease });
    // One rotation per key: about a turning axis, by the key's angle plus a steady spin.
    // Every other key is given as −q, the same rotation from the other hemisphere.
    const keys = new Float64Array(4 * s.keys.length);
    s.keys.forEach((k, i) => {
      const ax = [Math.cos(i), Math.sin(i), 1];
      const n = Math.hypot(...ax);
      const a = (k.angle + 1.1 * i) / 2;
      const sign = i % 2 ? -1 : 1;
      keys.set([(ax[0] / n) * Math.sin(a) * sign, (ax[1] / n) * Math.sin(a) * sign, (ax[2] / n) * Math.sin(a) * sign, Math.cos(a) * sign], 4 * i);
    });
    this.built = { animation, curve, keys, samples: curve.sample(200), points, closed };
  }

  free() {
    if (this.built) {
      this.built.animation.free();
      this.built.curve.free();
      this.built = null;
    }
  }

  /** Perspective projection of a world point for the panel centred at (cx, cy). */
  project([x, y, z], cx, cy, f) {
    const cy_ = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const x1 = cy_ * x + sy * z, z1 = -sy * x + cy_ * z;
    const y1 = cp * y - sp * z1, z2 = sp * y + cp * z1;
    const d = 900;
    const k = f * (d / (d + z2));
    return [cx + k * x1, cy + k * y1];
  }

  draw(colors) {
    if (!this.built && !this.error) this.update();
    if (this.error) {
      canvasMessage(this.canvas, this.error, colors.key);
      throw new Error(this.error);
    }
    const { canvas, store } = this;
    const { animation, keys, samples, points, closed } = this.built;
    const core = store.core;
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr)) canvas.width = Math.round(w * dpr);
    if (canvas.height !== Math.round(h * dpr)) canvas.height = Math.round(h * dpr);
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    // Three panels side by side, or, on a narrow canvas (a phone), one above the other, so
    // that neither the views nor their labels overlap.
    const column = w < 600;
    const [pw, ph] = column ? [w, h / 3] : [w / 3, h];
    const f = Math.min(pw / 1000, ph / 720);
    const t = store.time;
    const pos = [...animation.positionAt(t)];
    const u = animation.uAt(t);
    this.rotations = {};
    MODES.forEach(([mode, label], k) => {
      const [ox, oy] = column ? [0, ph * k] : [pw * k, 0];
      const cx = ox + pw / 2, cy = oy + ph * 0.55;
      const P = (p) => this.project(p, cx, cy, f);
      ctx.save();
      ctx.beginPath();
      ctx.rect(ox, oy, pw, ph);
      ctx.clip();
      ctx.beginPath();
      for (let i = 0; i < samples.length; i += 3) {
        const [x, y] = P([samples[i], samples[i + 1], samples[i + 2]]);
        i ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
      }
      ctx.strokeStyle = colors.curve;
      ctx.lineWidth = 1.5;
      ctx.stroke();
      ctx.fillStyle = colors.key;
      for (const p of points) {
        const [x, y] = P(p);
        ctx.fillRect(x - 2.5, y - 2.5, 5, 5);
      }
      const q = core.interpolateQuaternions(keys, closed, mode, u);
      this.rotations[mode] = [...q];
      const m = core.rotationAxes(q);
      const o = P(pos);
      ["#d23b2b", "#1f8a4c", "#2458d6"].forEach((c, j) => {
        const tip = P([pos[0] + 90 * m[3 * j], pos[1] + 90 * m[3 * j + 1], pos[2] + 90 * m[3 * j + 2]]);
        ctx.beginPath();
        ctx.moveTo(o[0], o[1]);
        ctx.lineTo(tip[0], tip[1]);
        ctx.strokeStyle = c;
        ctx.lineWidth = 3;
        ctx.stroke();
      });
      ctx.fillStyle = colors.fg;
      ctx.font = "12px system-ui, sans-serif";
      ctx.textAlign = "center";
      ctx.fillText(label, cx, oy + 16);
      ctx.restore();
    });
  }
}
