// Zoom and pan of the stage: Ctrl (or ⌘) + wheel and a trackpad's pinch zoom about the
// pointer, a middle-button drag pans, two fingers on a touch screen pinch and pan together,
// and the buttons below the timeline fit the scene, go back to the board, or zoom about the
// centre. The view alone changes: no edit, nothing saved. A scene
// that arrives beyond the board, or tiny on it, is fitted (`arrive`).
import { WORLD, isOnBoard } from "./view.js";

/** The box of the scene's curve (its Bézier points, handles and all) and keys. */
export function sceneBox(store) {
  const b = store.curve.toBezier();
  const d = store.curve.dim;
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  const add = (x, y) => {
    [x0, y0, x1, y1] = [Math.min(x0, x), Math.min(y0, y), Math.max(x1, x), Math.max(y1, y)];
  };
  for (let i = 0; i < b.length; i += d) add(b[i], b[i + 1]);
  for (const k of store.scene.keys) add(k.x, k.y);
  return [x0, y0, x1, y1];
}

/** Whether a key of the scene lies beyond the board (only an opened scene has one: edits
 *  keep keys on it). */
export const offBoard = (scene) => !scene.keys.every(isOnBoard);

/** Whether the view shows none of the scene's keys. */
function noneShown(store, view) {
  const [w, h] = [view.canvas.clientWidth, view.canvas.clientHeight];
  return !store.scene.keys.some((k) => {
    const [x, y] = view.toScreen(k.x, k.y);
    return x >= 0 && x <= w && y >= 0 && y <= h;
  });
}

/** A scene this small (its box under a tenth of the board's shorter side) is drawn fitted:
 *  one in 0..1 units, say. */
function tiny(store) {
  const [x0, y0, x1, y1] = sceneBox(store);
  return Math.max(x1 - x0, y1 - y0) < Math.min(WORLD.width, WORLD.height) / 10;
}

/**
 * Zoom, pan and the buttons; returns `arrive()`, for a scene that has just been opened (a
 * file, a link, the saved entry, Recover, Reset, a tour step): fitted when it lies beyond
 * the board or is tiny on it, else the board, when the view shows none of it. Undo and
 * Redo arrive too; other edits leave the view alone (Board stays Board).
 */
export function bindZoom(store, view, { fit, board, zoomIn, zoomOut }, { cancelGesture = () => {} } = {}) {
  const arrive = () => {
    if (offBoard(store.scene) || tiny(store)) {
      if (noneShown(store, view) || view.zoom === 1) view.fit(sceneBox(store));
    } else if (noneShown(store, view)) {
      view.reset();
    }
  };
  arrive();
  store.on("change", (how) => {
    if (how === "undo" || how === "redo") arrive();
  });
  const c = view.canvas;
  const local = (e) => {
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  c.addEventListener("wheel", (e) => {
    if (!(e.ctrlKey || e.metaKey)) return; // a plain wheel scrolls the page
    e.preventDefault();
    view.zoomAt(...local(e), Math.exp(-Math.max(-100, Math.min(100, e.deltaY)) * 0.01));
  }, { passive: false });
  let pan = null;
  c.addEventListener("pointerdown", (e) => {
    if (e.button !== 1) return;
    pan = local(e);
    c.setPointerCapture?.(e.pointerId);
    e.preventDefault();
  });
  c.addEventListener("pointermove", (e) => {
    if (!pan) return;
    const at = local(e);
    view.panBy(at[0] - pan[0], at[1] - pan[1]);
    pan = at;
  });
  const end = () => (pan = null);
  c.addEventListener("pointerup", end);
  c.addEventListener("pointercancel", end);
  bindPinch(c, view, local, cancelGesture);
  const middle = () => [c.clientWidth / 2, c.clientHeight / 2];
  fit.addEventListener("click", () => view.fit(sceneBox(store)));
  board.addEventListener("click", () => view.reset());
  zoomIn.addEventListener("click", () => view.zoomAt(...middle(), 1.5));
  zoomOut.addEventListener("click", () => view.zoomAt(...middle(), 1 / 1.5));
  return { arrive };
}

/**
 * Two fingers on the canvas: their distance zooms and their midpoint pans, together. The
 * second finger's touch never reaches the editor (a capturing listener stops it), and the
 * first finger's gesture is undone (`cancelGesture`): a pinch adds and moves no key.
 */
function bindPinch(c, view, local, cancelGesture) {
  const touches = new Map(); // pointerId -> canvas point
  let pinch = null; // { d, m }: the fingers' distance and midpoint last seen
  const shape = () => {
    const [a, b] = [...touches.values()];
    return { d: Math.hypot(b[0] - a[0], b[1] - a[1]), m: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2] };
  };
  c.addEventListener("pointerdown", (e) => {
    if (e.pointerType !== "touch") return;
    touches.set(e.pointerId, local(e));
    if (touches.size < 2) return;
    e.stopImmediatePropagation();
    e.preventDefault();
    if (touches.size === 2) {
      cancelGesture();
      pinch = shape();
    }
  }, { capture: true });
  c.addEventListener("pointermove", (e) => {
    if (!touches.has(e.pointerId)) return;
    touches.set(e.pointerId, local(e));
    if (!pinch || touches.size !== 2) return;
    e.stopImmediatePropagation();
    const now = shape();
    // The world point under the old midpoint goes under the new one, then scales about it.
    view.panBy(now.m[0] - pinch.m[0], now.m[1] - pinch.m[1]);
    if (pinch.d > 0 && now.d > 0) view.zoomAt(...now.m, now.d / pinch.d);
    pinch = now;
  }, { capture: true });
  const lift = (e) => {
    if (!touches.delete(e.pointerId)) return;
    if (touches.size < 2) pinch = null;
  };
  c.addEventListener("pointerup", lift, { capture: true });
  c.addEventListener("pointercancel", lift, { capture: true });
}
