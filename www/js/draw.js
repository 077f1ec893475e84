// Drawing the stage in world units. Every position comes from the core or the scene.
import { WORLD } from "./view.js";

/** The colours of the current scheme, read from the CSS once per frame. */
export function palette() {
  const css = getComputedStyle(document.documentElement);
  const get = (name) => css.getPropertyValue(name).trim();
  return {
    curve: get("--curve"),
    key: get("--key"),
    handle: get("--muted"),
    object: get("--object"),
    select: get("--focus"),
    fg: get("--fg"),
    bg: get("--panel"),
  };
}

/** Where a key's rotation knob sits, in world units: `px` screen pixels along its angle. */
export function knobPosition(key, px, view) {
  const r = px / view.scale;
  return [key.x + r * Math.cos(key.angle), key.y + r * Math.sin(key.angle)];
}

/** Hermite's tangent handle: the Bézier point key + tangent / 3. */
export function tangentHandle(key, tangent) {
  return [key.x + tangent[0] / 3, key.y + tangent[1] / 3];
}

/** Digits as subscripts, for the names of points and rows: "P01" → "P₀₁". */
export const subscript = (name) => name.replace(/\d/g, (d) => "₀₁₂₃₄₅₆₇₈₉"[d]);

/** How far outside the view (in view sizes) a segment may reach and still be drawn as
 *  one canvas cubic: the canvas flattens a cubic in proportion to its size, so one with a
 *  control point at 1e8 takes seconds to stroke. */
const FAR = 20;
/** Points of the core's curve that stand in for a far segment. */
const FAR_SAMPLES = 64;

/** Stroke a curve through its exact Bézier form (toBezier), as d3-shape does; a segment
 *  reaching far out of the view is drawn through the core's points instead, and one wholly
 *  out of it not at all. */
export function strokeCurve(ctx, curve, view, { width = 3, style }) {
  const v = curve.toBezier();
  const m = curve.segmentCount;
  // The view in world units (the board, unless zoomed or panned).
  const [x0, y0] = view.toWorld(0, 0);
  const [x1, y1] = view.toWorld(view.canvas.clientWidth || WORLD.width, view.canvas.clientHeight || WORLD.height);
  const [w, h] = [x1 - x0, y1 - y0];
  const near = (x, y) => x > x0 - FAR * w && x < x1 + FAR * w && y > y0 - FAR * h && y < y1 + FAR * h;
  ctx.beginPath();
  ctx.moveTo(v[0], v[1]);
  for (let i = 2, s = 0; i + 6 <= v.length; i += 6, s++) {
    const xs = [v[i - 2], v[i], v[i + 2], v[i + 4]];
    const ys = [v[i - 1], v[i + 1], v[i + 3], v[i + 5]];
    if (xs.every((x, k) => near(x, ys[k]))) {
      ctx.bezierCurveTo(v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4], v[i + 5]);
    } else if (Math.max(...xs) < x0 || Math.min(...xs) > x1 || Math.max(...ys) < y0 || Math.min(...ys) > y1) {
      ctx.moveTo(v[i + 4], v[i + 5]); // the hull, and so the segment, is out of the view
    } else {
      for (let k = 1; k <= FAR_SAMPLES; k++) ctx.lineTo(...curve.pointAt((s + k / FAR_SAMPLES) / m));
    }
  }
  ctx.lineWidth = width / view.scale;
  ctx.strokeStyle = style;
  ctx.stroke();
}

function line(ctx, a, b) {
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
}

/** Bezier inner points and hermite tangents, with the lines that tie them to their keys. */
export function drawHandles(ctx, scene, view, colors) {
  const px = 1 / view.scale;
  ctx.beginPath();
  const ends = [];
  const n = scene.keys.length;
  if (scene.handles) {
    scene.handles.forEach(([h1, h2], i) => {
      const a = scene.keys[i], b = scene.keys[(i + 1) % n];
      line(ctx, [a.x, a.y], h1);
      line(ctx, [b.x, b.y], h2);
      ends.push(h1, h2);
    });
  }
  if (scene.tangents) {
    scene.keys.forEach((k, i) => {
      const h = tangentHandle(k, scene.tangents[i]);
      line(ctx, [k.x, k.y], h);
      ends.push(h);
    });
  }
  ctx.lineWidth = px;
  ctx.strokeStyle = colors.handle;
  ctx.stroke();
  ctx.fillStyle = colors.handle;
  for (const [x, y] of ends) ctx.fillRect(x - 4 * px, y - 4 * px, 8 * px, 8 * px);
}

/** Keys as dots, the selected one ringed, each with its rotation knob (none when a track
 *  keys the rotation, or when `knobs` is false). */
export function drawKeys(ctx, scene, view, selected, colors, { knobs = true } = {}) {
  const px = 1 / view.scale;
  knobs &&= !scene.tracks?.rotation; // a rotation track keys the angles in time instead
  scene.keys.forEach((k, i) => {
    ctx.fillStyle = colors.key;
    if (knobs) {
      const [kx, ky] = knobPosition(k, 26, view);
      ctx.beginPath();
      ctx.moveTo(k.x, k.y);
      ctx.lineTo(kx, ky);
      ctx.lineWidth = px;
      ctx.strokeStyle = colors.key;
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(kx, ky, 3.5 * px, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.beginPath();
    ctx.arc(k.x, k.y, 6.5 * px, 0, 2 * Math.PI);
    ctx.fill();
    if (i === selected) {
      ctx.beginPath();
      ctx.arc(k.x, k.y, 11 * px, 0, 2 * Math.PI);
      ctx.lineWidth = 2.5 * px;
      ctx.strokeStyle = colors.select;
      ctx.stroke();
    }
  });
}

/** The keyframed object: an arrow at (x, y) pointing along `angle`, scaled. */
export function drawObject(ctx, x, y, angle, scale, view, color, alpha = 1) {
  const s = (scale / view.scale) * 1.2;
  ctx.save();
  ctx.globalAlpha = alpha;
  ctx.translate(x, y);
  ctx.rotate(angle);
  ctx.scale(s, s);
  ctx.beginPath();
  ctx.moveTo(16, 0);
  ctx.lineTo(-10, 11);
  ctx.lineTo(-5, 0);
  ctx.lineTo(-10, -11);
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill();
  ctx.restore();
}

/**
 * The object as the animation has it at `time`: placed, turned, scaled by the `scale`
 * channel and faded by the `opacity` channel (clamped to [0, 1]) where it has them.
 * Returns `{ x, y, angle, scale, opacity }`.
 */
export function drawObjectAt(ctx, animation, time, view, color) {
  const [x, y, angle] = animation.stateView(time);
  const channels = animation.channelsAt(time);
  const scale = channels.scale ?? 1;
  const opacity = Math.min(Math.max(channels.opacity ?? 1, 0), 1);
  drawObject(ctx, x, y, angle, scale, view, color, opacity);
  return { x, y, angle, scale, opacity };
}

/** The grid's step in world units (board pixels): what a dragged or added key snaps to. */
export const GRID = 20;

/**
 * The grid over the visible part of the world: lines every GRID units, every fifth darker;
 * zoomed far out, every fifth (or 25th …) line only, so that lines stay ≥ 8 px apart.
 */
export function drawGrid(ctx, view, colors) {
  const [x0, y0] = view.toWorld(0, 0);
  const [x1, y1] = view.toWorld(view.canvas.clientWidth, view.canvas.clientHeight);
  let step = GRID;
  while (step * view.scale < 8) step *= 5;
  ctx.strokeStyle = colors.fg;
  ctx.lineWidth = 1 / view.scale;
  for (const [major, alpha] of [[false, 0.07], [true, 0.16]]) {
    const s = major ? step * 5 : step;
    ctx.globalAlpha = alpha;
    ctx.beginPath();
    for (let x = Math.ceil(x0 / s) * s; x <= x1; x += s) {
      ctx.moveTo(x, y0);
      ctx.lineTo(x, y1);
    }
    for (let y = Math.ceil(y0 / s) * s; y <= y1; y += s) {
      ctx.moveTo(x0, y);
      ctx.lineTo(x1, y);
    }
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}

/** (x, y) on the nearest grid point. */
export const snapToGrid = (x, y) => [Math.round(x / GRID) * GRID, Math.round(y / GRID) * GRID];
