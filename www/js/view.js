// The canvas and its world ↔ screen transform. World units are the scene's own
// (CSS pixels of a 960 × 600 board); the canvas backing store follows devicePixelRatio.

export const WORLD = { width: 960, height: 600 };

/** Whether the point (a key) lies on the board. */
export const isOnBoard = ({ x, y }) => x >= 0 && x <= WORLD.width && y >= 0 && y <= WORLD.height;

/** The zoom's range, against the board fitted to the canvas: wide enough for a scene in 0..1
 *  units and one a million units across. */
export const ZOOM = { min: 1e-6, max: 1e6 };

export class View {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.scale = 1;
    this.offset = { x: 0, y: 0 };
    /** The zoom over the board's fit, and the world point at the canvas's centre. */
    this.zoom = 1;
    this.center = { x: WORLD.width / 2, y: WORLD.height / 2 };
    this.resize();
  }

  /** Fit the board into the canvas's CSS box, then zoom and pan; returns true when the
   *  size changed. */
  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    // Within the canvas sizes browsers draw (Chromium: 16,384 px a side): a huge player
    // draws at fewer device pixels rather than not at all.
    const dpr = Math.min(window.devicePixelRatio || 1, 16384 / Math.max(w, h, 1));
    const bw = Math.max(1, Math.round(w * dpr));
    const bh = Math.max(1, Math.round(h * dpr));
    const changed = this.canvas.width !== bw || this.canvas.height !== bh;
    this.canvas.width = bw;
    this.canvas.height = bh;
    this.dpr = dpr;
    this.base = Math.min(w / WORLD.width, h / WORLD.height) || 1;
    this.scale = this.base * this.zoom;
    this.offset = { x: w / 2 - this.center.x * this.scale, y: h / 2 - this.center.y * this.scale };
    return changed;
  }

  /** Zoom by `factor` about the canvas point (sx, sy), which stays over the same world point. */
  zoomAt(sx, sy, factor) {
    const [wx, wy] = this.toWorld(sx, sy);
    this.zoom = Math.min(Math.max(this.zoom * factor, ZOOM.min), ZOOM.max);
    const scale = this.base * this.zoom;
    const { clientWidth: w, clientHeight: h } = this.canvas;
    this.center = { x: wx - (sx - w / 2) / scale, y: wy - (sy - h / 2) / scale };
    this.resize();
  }

  /** Pan by (dx, dy) CSS pixels. */
  panBy(dx, dy) {
    this.center = { x: this.center.x - dx / this.scale, y: this.center.y - dy / this.scale };
    this.resize();
  }

  /** Show the box `[x0, y0, x1, y1]` (world units) whole, with a margin; a box of no size
   *  is shown at the board's scale. */
  fit([x0, y0, x1, y1]) {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    const [bw, bh] = [x1 - x0, y1 - y0];
    const scale = bw > 0 || bh > 0 ? 0.85 * Math.min(bw > 0 ? w / bw : Infinity, bh > 0 ? h / bh : Infinity) : this.base;
    this.zoom = Math.min(Math.max(scale / this.base, ZOOM.min), ZOOM.max);
    this.center = { x: (x0 + x1) / 2, y: (y0 + y1) / 2 };
    this.resize();
  }

  /** Back to the board, whole. */
  reset() {
    this.zoom = 1;
    this.center = { x: WORLD.width / 2, y: WORLD.height / 2 };
    this.resize();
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
