// The mathematics drawn over the stage, each from the core's own numbers: control polygon
// and B-spline A-frames, de Casteljau's construction, adaptive subdivision, continuity at the
// joints, tangent/acceleration/curvature and the curvature comb, a ghost of another kind,
// and an onion skin of the in-betweens.
import { pathSpec, withKind } from "./scene.js";
import { drawObject, strokeCurve, subscript } from "./draw.js";

export const OVERLAYS = ["polygon", "decasteljau", "subdivision", "continuity", "frenet", "ghost", "onion"];

/** What the overlays show, beside the scene (not part of it, not undone). */
export function defaultShow() {
  return {
    on: Object.fromEntries(OVERLAYS.map((o) => [o, false])),
    u: 0.3,
    epsilon: 0.01,
    tolerance: 0.5,
    ghost: "natural",
    fps: 12,
  };
}

const pts = (v, dim = 2) => {
  const out = [];
  for (let i = 0; i < v.length; i += dim) out.push([v[i], v[i + 1]]);
  return out;
};

function polyline(ctx, points, close = false) {
  ctx.beginPath();
  points.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  if (close) ctx.closePath();
}

function dots(ctx, points, r, color) {
  ctx.fillStyle = color;
  for (const [x, y] of points) {
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
  }
}

/** World units drawn per unit of dQ/du and of d²Q/du² by the tangent overlay. */
export const TANGENT_SCALE = 0.08;
export const ACCELERATION_SCALE = 0.008;

/** Colour of a subdivision depth. */
const depthColor = (d) => `hsl(${(d * 47) % 360} 70% 45%)`;

export class Overlays {
  constructor(store) {
    this.store = store;
    this.show = defaultShow();
    this.stats = { flatten: 0, tolerance: 0 };
    this.badges = [];
  }

  /**
   * Draw the overlays that are on, under (`layer` "under") or over the curve, each through
   * `piece(name, f)`, which keeps one that throws from stopping the others.
   */
  draw(ctx, view, colors, layer, piece = (name, f) => f()) {
    const { show } = this;
    const px = 1 / view.scale;
    const each = (list) => {
      for (const [key, name, f] of list) if (show.on[key]) piece(name, f);
    };
    if (layer === "under") {
      each([
        ["ghost", "Ghost", () => this.ghost(ctx, view, colors)],
        ["onion", "Onion skin", () => this.onion(ctx, view, colors)],
      ]);
      return;
    }
    this.badges = [];
    each([
      ["subdivision", "Adaptive subdivision", () => this.subdivision(ctx, view, colors)],
      ["polygon", "Control polygon", () => this.polygon(ctx, px, colors)],
      ["decasteljau", "de Casteljau", () => this.decasteljau(ctx, px, colors)],
      ["frenet", "Tangent, acceleration, curvature", () => this.frenet(ctx, px, colors)],
      ["continuity", "Continuity", () => (this.badges = this.continuity(ctx, view))],
    ]);
  }

  /** The scene's own points joined in order, and the Bézier polygon of every segment:
   *  for B-splines the A-frames, thirds of the de Boor legs and their midpoints. */
  polygon(ctx, px, colors) {
    const { store } = this;
    const own = pathSpec(store.scene).points;
    ctx.setLineDash([]);
    polyline(ctx, own, store.scene.closed);
    ctx.lineWidth = 1.2 * px;
    ctx.strokeStyle = colors.fg;
    ctx.globalAlpha = 0.5;
    ctx.stroke();
    const bez = pts(store.curve.toBezier());
    polyline(ctx, bez);
    ctx.setLineDash([4 * px, 3 * px]);
    ctx.strokeStyle = colors.handle;
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
    dots(ctx, bez, 2.5 * px, colors.handle);
  }

  /**
   * de Casteljau's construction at u, in the segment holding it, as Pomax draws it: the two
   * halves of `split(u)` with their own control polygons (faint, dashed), the levels of
   * lerps with every point labelled (P₀…P₃, then P₀₁…, down to the traced point), and the
   * ratio t : 1 − t of the segment's local t.
   */
  decasteljau(ctx, px, colors) {
    const { curve } = this.store;
    const u = this.show.u;
    const m = curve.segmentCount;
    // The segment the core takes u in: a closed curve's u = 1 is its seam, segment 1's t = 0.
    const seam = curve.closed && u >= 1;
    const segment = seam ? 0 : Math.min(Math.floor(u * m), m - 1);
    const t = seam ? 0 : Math.min(Math.max(u * m - segment, 0), 1);
    for (const [half, color] of curve.split(u).map((h, i) => [pts(h), i ? "#1f8a4c" : "#c93a24"])) {
      polyline(ctx, half);
      ctx.setLineDash([5 * px, 4 * px]);
      ctx.lineWidth = 1.2 * px;
      ctx.strokeStyle = color;
      ctx.globalAlpha = 0.45;
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    }
    const levels = curve.deCasteljau(u);
    const hues = [colors.handle, "#d08a00", "#8a4cc9"];
    levels.slice(0, 3).forEach((l, i) => {
      const p = pts(l);
      polyline(ctx, p);
      ctx.lineWidth = 1.5 * px;
      ctx.strokeStyle = hues[i];
      ctx.stroke();
      dots(ctx, p, 3 * px, hues[i]);
    });
    const [q] = pts(levels[3]);
    dots(ctx, [q], 6 * px, colors.select);
    this.decasteljauPoint = q;
    // Labels: level k's points are P with the indices they blend, P₀₁ = lerp(P₀, P₁, t).
    ctx.font = `${11 * px}px system-ui, sans-serif`;
    ctx.textBaseline = "bottom";
    ctx.fillStyle = colors.fg;
    const labels = [];
    levels.forEach((l, k) => pts(l).forEach(([x, y], i) => {
      const name = "P" + subscript(Array.from({ length: k + 1 }, (_, j) => i + j).join(""));
      ctx.fillText(name, x + 5 * px, y - 4 * px);
      labels.push(name);
    }));
    const ratio = `segment ${segment + 1}: t : 1 − t = ${t.toFixed(2)} : ${(1 - t).toFixed(2)}`;
    ctx.font = `${12 * px}px system-ui, sans-serif`;
    ctx.fillText(ratio, q[0] + 10 * px, q[1] + 20 * px);
    this.decasteljauLabels = { labels, ratio };
  }

  /** The pieces of flatten(ε) over the curve, coloured by depth, with a legend; the dots
   *  are flattenTolerance's vertices. */
  subdivision(ctx, view, colors) {
    const { store, show } = this;
    const px = 1 / view.scale;
    const d = store.curve.dim;
    const stride = 4 + 2 * d;
    const tree = store.curve.flattenTree(show.epsilon);
    const tol = pts(store.curve.flattenTolerance(show.tolerance), d);
    ctx.lineWidth = 4 * px;
    ctx.lineCap = "round";
    let deepest = 0;
    for (let i = 0; i < tree.length; i += stride) {
      ctx.beginPath();
      ctx.moveTo(tree[i + 4], tree[i + 5]);
      ctx.lineTo(tree[i + 4 + d], tree[i + 5 + d]);
      ctx.strokeStyle = depthColor(tree[i + 3]);
      ctx.stroke();
      deepest = Math.max(deepest, tree[i + 3]);
    }
    ctx.lineCap = "butt";
    dots(ctx, tol, 2.2 * px, colors.fg);
    this.stats = { flatten: tree.length / stride, tolerance: tol.length - 1 };
    // The legend, in screen pixels at the stage's bottom-left.
    ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    const y = view.canvas.clientHeight - 14;
    ctx.font = "12px system-ui, sans-serif";
    ctx.textBaseline = "middle";
    ctx.fillStyle = colors.fg;
    ctx.fillText("depth", 8, y);
    for (let k = 0; k <= deepest; k++) {
      const x = 48 + 26 * k;
      ctx.fillStyle = depthColor(k);
      ctx.fillRect(x, y - 5, 10, 10);
      ctx.fillStyle = colors.fg;
      ctx.fillText(String(k), x + 12, y);
    }
  }

  /** A badge at every joint with its class; returns where they are, for hovering. */
  continuity(ctx, view) {
    const { curve } = this.store;
    const m = curve.segmentCount;
    const px = 1 / view.scale;
    const out = [];
    ctx.font = `${11 * px}px system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    for (const j of curve.continuity()) {
      const [x, y] = curve.pointAt(j.joint / m);
      const bx = x + 16 * px, by = y - 16 * px;
      ctx.fillStyle = { C2: "#1f8a4c", C1: "#2458d6", G1: "#8a4cc9", C0: "#c93a24", none: "#000" }[j.class];
      ctx.fillRect(bx - 11 * px, by - 7 * px, 22 * px, 14 * px);
      ctx.fillStyle = "#fff";
      ctx.fillText(j.class, bx, by + 0.5 * px);
      out.push({ ...j, x: bx, y: by });
    }
    // Below each, the motion's continuity in time (`motionContinuity`): what a viewer sees,
    // after the speed mode and the ease. Outlined, to tell it from the curve's own.
    for (const j of this.store.animation.motionContinuity()) {
      if (!(j.joint >= 0)) continue; // a key of a timing track, not a joint
      const [x, y] = curve.pointAt(j.joint / m);
      const bx = x + 16 * px, by = y - 32 * px;
      const color = { C2: "#1f8a4c", C1: "#2458d6", G1: "#8a4cc9", C0: "#c93a24", none: "#000" }[j.class];
      ctx.fillStyle = "#fff";
      ctx.fillRect(bx - 11 * px, by - 7 * px, 22 * px, 14 * px);
      ctx.strokeStyle = color;
      ctx.lineWidth = px;
      ctx.strokeRect(bx - 11 * px, by - 7 * px, 22 * px, 14 * px);
      ctx.fillStyle = color;
      ctx.fillText(j.class, bx, by + 0.5 * px);
      out.push({ ...j, time: j.time, inTime: true, x: bx, y: by });
    }
    return out;
  }

  /** The joint badge under a screen point, if any. */
  badgeAt(view, sx, sy) {
    return this.badges.find((b) => {
      const [x, y] = view.toScreen(b.x, b.y);
      return Math.abs(x - sx) <= 12 && Math.abs(y - sy) <= 8;
    });
  }

  /** Tangent, acceleration and osculating circle at the object; the curvature comb. */
  frenet(ctx, px, colors) {
    const { store } = this;
    const c = store.curve;
    const comb = c.curvatureComb(Math.min(400, 24 * c.segmentCount + 1));
    const scale = 2000; // world units per unit curvature: a radius of 100 draws 20 long
    ctx.beginPath();
    const tips = [];
    for (let i = 0; i < comb.length; i += 4) {
      const tip = [comb[i] + scale * comb[i + 2], comb[i + 1] + scale * comb[i + 3]];
      ctx.moveTo(comb[i], comb[i + 1]);
      ctx.lineTo(tip[0], tip[1]);
      tips.push(tip);
    }
    ctx.lineWidth = px;
    ctx.strokeStyle = "#8a4cc9";
    ctx.globalAlpha = 0.55;
    ctx.stroke();
    polyline(ctx, tips);
    ctx.stroke();
    ctx.globalAlpha = 1;

    const u = store.animation.uAt(store.time);
    const [x, y] = c.pointAt(u);
    const m = c.segmentCount;
    const arrow = (v, k, color) => {
      ctx.beginPath();
      ctx.moveTo(x, y);
      ctx.lineTo(x + k * v[0], y + k * v[1]);
      ctx.lineWidth = 2.5 * px;
      ctx.strokeStyle = color;
      ctx.stroke();
    };
    // Derivatives per unit of u: the local t runs m times as fast as u, so dQ/du = m·dQ/dt
    // and d²Q/du² = m²·d²Q/dt², drawn at fixed scales (stated in the panel).
    arrow(c.derivativeAt(u, 1), TANGENT_SCALE * m, "#1f8a4c");
    arrow(c.derivativeAt(u, 2), ACCELERATION_SCALE * m * m, "#d08a00");
    // The osculating circle: its centre is p + κN / κ², from the core's curvature vector.
    const [kx, ky] = c.curvatureVectorAt(u);
    const k2 = kx * kx + ky * ky;
    if (k2 > 1e-12) {
      const r = 1 / Math.sqrt(k2);
      if (r < 5000) {
        ctx.beginPath();
        ctx.arc(x + kx / k2, y + ky / k2, r, 0, 2 * Math.PI);
        ctx.setLineDash([3 * px, 3 * px]);
        ctx.lineWidth = px;
        ctx.strokeStyle = colors.fg;
        ctx.globalAlpha = 0.5;
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.globalAlpha = 1;
      }
    }
  }

  ghost(ctx, view, colors) {
    const { store, show } = this;
    let g;
    try {
      const spec = pathSpec(withKind(store.scene, show.ghost, store.core));
      if (show.ghost === "catmull-rom") spec.alpha = store.scene.alpha === 0 ? 0.5 : 0;
      g = new store.core.Curve(spec);
    } catch {
      return; // the other kind may need more keys than there are
    }
    const px = 1 / view.scale;
    ctx.setLineDash([6 * px, 4 * px]);
    ctx.globalAlpha = 0.45;
    strokeCurve(ctx, g, view, { width: 2, style: colors.fg });
    g.free();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }

  /** The in-betweens of one cycle as fading ghosts, each at its own scale; the object solid
   *  where it passes the joints (the keys of the interpolating kinds). */
  onion(ctx, view, colors) {
    const { store, show } = this;
    const a = store.animation;
    const states = a.inbetweens(show.fps);
    const n = states.length / 3;
    if (n > MAX_ONION_FRAMES) {
      throw new Error(`${n} in-betweens at ${show.fps} fps are too many to draw (at most ${MAX_ONION_FRAMES}); shorten the duration or lower the fps`);
    }
    const scaleAt = (t) => a.channelsAt(t).scale ?? 1;
    for (let k = 0; k < n; k++) {
      const s = scaleAt(k / show.fps);
      drawObject(ctx, states[3 * k], states[3 * k + 1], states[3 * k + 2], s * 0.8, view, colors.object, 0.12 + 0.3 * (k / n));
    }
    const times = a.jointTimes();
    const keys = a.sampleStates(times);
    for (let k = 0; k < times.length; k++) {
      drawObject(ctx, keys[3 * k], keys[3 * k + 1], keys[3 * k + 2], scaleAt(times[k]) * 0.9, view, colors.key, 0.9);
    }
  }

  /** The time of the onion skin's in-between under the screen point (sx, sy), within
   *  `radius` px, or null (none there, or the onion skin off or undrawable). */
  inbetweenAt(view, sx, sy, radius) {
    const { store, show } = this;
    if (!show.on.onion) return null;
    let states;
    try {
      states = store.animation.inbetweens(show.fps);
    } catch {
      return null;
    }
    let best = null;
    let bestD = radius;
    for (let k = 0; 3 * k < states.length; k++) {
      const [x, y] = view.toScreen(states[3 * k], states[3 * k + 1]);
      const d = Math.hypot(x - sx, y - sy);
      if (d <= bestD) [best, bestD] = [k / show.fps, d];
    }
    return best;
  }
}

/** The most in-betweens the onion skin draws: more is a smear, and a slow frame. */
const MAX_ONION_FRAMES = 2000;
