// The canvas and its world ↔ screen transform. World units are the scene's own
// (CSS pixels of a 960 × 600 board); the canvas backing store follows devicePixelRatio.

export const WORLD = { width: 960, height: 600 };

export class View {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.scale = 1;
    this.offset = { x: 0, y: 0 };
    this.resize();
  }

  /** Fit the board into the canvas's CSS box; returns true when the size changed. */
  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const bw = Math.max(1, Math.round(w * dpr));
    const bh = Math.max(1, Math.round(h * dpr));
    const changed = this.canvas.width !== bw || this.canvas.height !== bh;
    this.canvas.width = bw;
    this.canvas.height = bh;
    this.dpr = dpr;
    this.scale = Math.min(w / WORLD.width, h / WORLD.height);
    this.offset = { x: (w - WORLD.width * this.scale) / 2, y: (h - WORLD.height * this.scale) / 2 };
    return changed;
  }

  /** World point → CSS pixel within the canvas. */
  toScreen(x, y) {
    return [this.offset.x + x * this.scale, this.offset.y + y * this.scale];
  }

  /** CSS pixel within the canvas → world point. */
  toWorld(x, y) {
    return [(x - this.offset.x) / this.scale, (y - this.offset.y) / this.scale];
  }

  /** Clear, and set the transform so drawing happens in world units. */
  begin() {
    const { ctx, dpr } = this;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.setTransform(dpr * this.scale, 0, 0, dpr * this.scale, dpr * this.offset.x, dpr * this.offset.y);
  }

  /** Lines of text at the stage's top-left, in screen pixels (the messages of failed parts). */
  message(lines, color) {
    const { ctx, dpr } = this;
    ctx.save();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.font = "600 13px system-ui, sans-serif";
    ctx.textBaseline = "top";
    ctx.fillStyle = color;
    lines.forEach((l, i) => ctx.fillText(l.length > 140 ? l.slice(0, 139) + "…" : l, 8, 8 + 18 * i));
    ctx.restore();
  }
}

/** A canvas cleared and showing one line of `message`: where a plot or view could not draw. */
export function canvasMessage(canvas, message, color) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  canvas.width = Math.max(1, Math.round(w * dpr));
  canvas.height = Math.max(1, Math.round(h * dpr));
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = color;
  ctx.font = "12px system-ui, sans-serif";
  ctx.textBaseline = "top";
  const max = Math.max(20, Math.floor(w / 6.5));
  ctx.fillText(message.length > max ? message.slice(0, max - 1) + "…" : message, 6, 6);
}
