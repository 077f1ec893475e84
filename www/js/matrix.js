// The mathematics as numbers: Q(t) = T · M · G of one segment, live. The segment is the one
// under the pointer when it is near the curve, else the object's; every number is the core's
// (`Curve.segmentBasis`): the segment's own basis M, its geometry G, T at t, and Q(t).

import { subscript } from "./draw.js";

const NEAR = 12; // screen pixels from the curve that make its segment the focus


/** A number for the table: at most `digits` decimals, no trailing zeros, no "-0". */
function num(x, digits) {
  const s = Number(x.toFixed(digits));
  return Object.is(s, -0) ? "0" : String(s);
}

/** An entry of M: a sixth, third or half as the fraction it is (B-spline's 1/6, 2/3),
 *  else as `num`. */
function entry(x) {
  const k = Math.round(x * 6);
  if (Math.abs(x * 6 - k) > 1e-12 || k % 6 === 0) return num(x, 3);
  const [n, d] = k % 3 === 0 ? [k / 3, 2] : k % 2 === 0 ? [k / 2, 3] : [k, 6];
  return `${n}/${d}`;
}

/** Why a segment has the basis it has, for the caption. */
function basisNote(scene, basis) {
  if (scene.kind === "catmull-rom" && basis === "hermite") return "Hermite's, with the tangents this segment's knots give (α ≠ 0)";
  if (scene.kind === "catmull-rom") return scene.tension ? `cardinal, tension ${scene.tension}` : "Catmull-Rom's";
  if (scene.kind === "natural") return "Hermite's, with the tangents of the C2 solve";
  if (scene.kind === "bspline" && scene.clamped && !scene.closed) return "uniform B-spline (clamped: the ends repeat the end points in G)";
  return { linear: "linear", hermite: "Hermite's", bezier: "Bézier's (Bernstein)", bspline: "uniform B-spline", cardinal: "cardinal" }[basis];
}

export class MatrixTable {
  constructor(store, view, els) {
    this.store = store;
    this.view = view;
    this.els = els; // { caption, T, M, G, Q }
    this.pointer = null; // the focus under the pointer: { segment, t }, or null
    const c = view.canvas;
    c.addEventListener("pointermove", (e) => this.hover(e));
    c.addEventListener("pointerleave", () => (this.pointer = null));
    this.shown = "";
  }

  hover(e) {
    const r = this.view.canvas.getBoundingClientRect();
    const at = this.view.toWorld(e.clientX - r.left, e.clientY - r.top);
    const curve = this.store.curve;
    const { u, distance } = curve.nearest(at);
    this.pointer = distance * this.view.scale <= NEAR ? this.local(u) : null;
  }

  /** Segment and local t of the path's u. */
  local(u) {
    const m = this.store.curve.segmentCount;
    const segment = Math.min(Math.floor(u * m), m - 1);
    return { segment, t: Math.min(Math.max(u * m - segment, 0), 1) };
  }

  /** The segment and t in focus, and whose: the pointer's, else the object's. */
  focus() {
    const { store } = this;
    if (this.pointer && this.pointer.segment < store.curve.segmentCount) return { ...this.pointer, by: "under the pointer" };
    return { ...this.local(store.animation.uAt(store.time)), by: "the object's" };
  }

  draw() {
    const { store, els } = this;
    const f = this.focus();
    const s = store.curve.segmentBasis(f.segment, f.t);
    const dim = store.curve.dim;
    // The rows G uses (linear uses two: T = [t 1], M 2×2), named as the core names them.
    const used = s.rows.map((r, j) => (r === "0" ? -1 : j)).filter((j) => j >= 0);
    const powers = s.basis === "linear" ? [2, 3] : [0, 1, 2, 3]; // of T = [t³ t² t 1]
    const cells = {
      T: [powers.map((k) => num(s.T[k], 3))],
      M: powers.map((k) => used.map((j) => entry(s.matrix[k][j]))),
      G: used.map((j) => [subscript(s.rows[j]), ...Array.from({ length: dim }, (_, d) => num(s.geometry[j * dim + d], 1))]),
      Q: [[...s.point].map((x) => num(x, 1))],
    };
    const caption = `Segment ${f.segment + 1} of ${store.curve.segmentCount} at t = ${num(f.t, 3)} (${f.by}); M is ${basisNote(store.scene, s.basis)}.`;
    const key = JSON.stringify([cells, caption]);
    if (key === this.shown) return; // nothing changed: no DOM work
    this.shown = key;
    els.caption.textContent = caption;
    for (const [name, table] of Object.entries(cells)) fill(els[name], table, name === "G");
  }
}

/** The table's cells, replaced; in G the first cell of each row names it. */
function fill(table, rows, named) {
  table.replaceChildren(...rows.map((row) => {
    const tr = document.createElement("tr");
    row.forEach((text, i) => {
      const cell = document.createElement(named && i === 0 ? "th" : "td");
      if (named && i === 0) cell.scope = "row";
      cell.textContent = text;
      tr.append(cell);
    });
    return tr;
  }));
}
