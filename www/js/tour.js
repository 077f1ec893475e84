// A guided tour: short steps in order, each setting up the scene and overlays that show
// one idea. Loading a step is an ordinary edit (undoable), so nothing of the person's is lost.
import { defaultScene } from "./scene.js";

const key = (x, y, angle = 0, scale = 1) => ({ x, y, angle, scale });
const row = (ys, x0 = 140, dx = 150) => ys.map((y, i) => key(x0 + i * dx, y));

/** Scene fields over the default scene. */
const scene = (over) => ({ ...defaultScene(), closed: false, orient: "path", loop: "repeat", ...over });

/** The path the timing steps share: a centripetal Catmull-Rom wave of five keys. */
const WAVE = { kind: "catmull-rom", alpha: 0.5, keys: row([420, 200, 400, 180, 380], 160, 160) };

export const STEPS = [
  {
    title: "Linear in-betweens",
    text: "Keys fix the important poses; the computer fills in the frames between. The simplest in-between moves in a straight line at constant speed between two keys. The faded arrows are the in-betweens at 12 frames per second; the red ones are the keys.",
    scene: scene({ kind: "linear", keys: row([420, 180, 420, 180, 420]), orient: "fixed" }),
    overlays: ["onion"],
  },
  {
    title: "A Hermite segment",
    text: "A Hermite segment is fixed by two end points and the tangent (velocity) at each. Drag the square handles: they set the tangents, and the curve leaves and enters each key along them.",
    scene: scene({ kind: "hermite", keys: [key(200, 330), key(760, 330)], tangents: [[480, -720], [480, 720]] }),
    overlays: ["frenet"],
  },
  {
    title: "The same segment as a Bézier",
    text: "The same cubic, written with four control points: the ends, and a third of each tangent along from them (P₀ + T₀/3 and P₁ − T₁/3). The curve stays inside the polygon of its control points and touches only the ends.",
    scene: scene({ kind: "bezier", keys: [key(200, 330), key(760, 330)], handles: [[[360, 90], [600, 90]]] }),
    overlays: ["polygon"],
  },
  {
    title: "Joining segments: C0, C1, C2",
    text: "Segments that share an end point join with C0 continuity. If their tangents agree too, the joint is C1; with equal second derivatives, C2. The badges say which, and hovering one shows the jumps. Drag a handle at the middle key to break or mend the joint.",
    scene: scene({ kind: "bezier", keys: [key(120, 400), key(480, 300), key(840, 400)], handles: [[[200, 150], [380, 150]], [[580, 450], [760, 150]]] }),
    overlays: ["continuity", "polygon"],
  },
  {
    title: "B-splines and local control",
    text: "A cubic B-spline does not pass through its inner points (de Boor points); it is pulled towards them and is C2 everywhere, as the badges say. Clamped, as here (the end points repeated), it starts and ends at the first and last point. The dashed A-frames show how each segment's Bézier points come from thirds and midpoints of the legs. Moving one point changes only the four segments near it.",
    scene: scene({ kind: "bspline", keys: row([450, 150, 450, 150, 450, 150]), clamped: true }),
    overlays: ["polygon", "continuity"],
  },
  {
    title: "Catmull-Rom: through every key",
    text: "Catmull-Rom splines pass through every key, with the tangent at each key parallel to the line joining its neighbours. They keep local control but are in general only C1: the badges show the second derivative jumping at every joint (on evenly spaced, symmetric keys it can happen to match). The dashed ghost is the B-spline on the same points, which does not interpolate.",
    scene: scene({ kind: "catmull-rom", alpha: 0, keys: [key(120, 420), key(250, 160), key(470, 450), key(580, 200), key(790, 380), key(860, 140)] }),
    overlays: ["ghost", "continuity"],
    ghost: "bspline",
  },
  {
    title: "The natural C2 spline",
    text: "The natural spline passes through every key and is C2, found by solving one linear system for all tangents at once. The price: moving one key moves every segment. Drag a key and watch the far end of the curve; the ghost is Catmull-Rom.",
    scene: scene({ kind: "natural", keys: row([450, 150, 450, 150, 450, 150]) }),
    overlays: ["ghost", "continuity"],
    ghost: "catmull-rom",
  },
  {
    title: "de Casteljau's algorithm",
    text: "A point on a Bézier segment is found by repeated linear interpolation: lerp each leg of the control polygon at u, then the legs of the new polygon, until one point is left. Move the u slider.",
    scene: scene({ kind: "bezier", keys: [key(160, 460), key(800, 460)], handles: [[[260, 80], [740, 120]]], orient: "fixed" }),
    overlays: ["decasteljau", "polygon"],
  },
  {
    title: "Subdivision for display",
    text: "A canvas draws lines. Split a segment in half by de Casteljau until each piece's control polygon is barely longer than its chord: the colours show the depth of each piece. The black dots are the fewest chords within half a pixel.",
    scene: scene({ kind: "catmull-rom", alpha: 0.5, keys: [key(120, 300), key(330, 100), key(520, 460), key(700, 120), key(860, 380)] }),
    overlays: ["subdivision"],
  },
  {
    title: "Closed loops and wrap",
    text: "A closed curve joins its last key back to the first with the same continuity as at every other joint, and the animation wraps around it seamlessly. The badges say G1: with centripetal knots (α = 0.5) each segment has its own knot interval, so across a joint the tangent keeps its direction but not its length per unit of t. That is geometric continuity (G1), not parametric (C1): the curve is smooth, its parameter speed is not.",
    scene: { ...defaultScene(), orient: "path" },
    overlays: ["continuity"],
  },
  {
    title: "Constant speed",
    text: "With keyed timing each segment takes the same time, however long it is, so the speed jumps (red plot). Constant speed re-times the path by its arc length: the distance plot becomes a straight line.",
    scene: { ...defaultScene(), speed: "constant" },
    overlays: ["onion"],
  },
  {
    title: "Ease-in and ease-out",
    text: "An ease maps time to the fraction of the way travelled: starting slowly and stopping slowly reads as weight. The distance plot is now an S-curve, and the in-betweens bunch up at the ends.",
    scene: { ...defaultScene(), closed: false, loop: "pingpong", speed: "constant", ease: "cubic-in-out", keys: row([300, 200, 380, 220, 320]) },
    overlays: ["onion"],
  },
  {
    title: "Rotation",
    text: "The object can turn with the path's tangent, and each key can add its own rotation: drag the small knob beside a key. Angles are interpolated along the shorter arc, with the path's own kind and timing. In 3D (the view below the plots) rotations are quaternions: slerp turns at constant speed but kinks at the keys, the quaternion spline is smooth, and naive interpolation of the components flips the object where a key comes in the other hemisphere.",
    scene: { ...defaultScene(), orient: "path", keys: defaultScene().keys.map((k, i) => ({ ...k, angle: i % 2 ? 0.8 : 0 })) },
    overlays: [],
  },
  {
    title: "Bad things: overshoot",
    text: "Interpolating curves can swing past their keys. Here Catmull-Rom has tension −1 (its tangents doubled): on the flat stretches it bulges above and below the keys it passes. The dashed ghost is the natural spline: C2, but a step in the keys rings through every segment, the wiggles dying away from the step. In time the same happens with the back and elastic eases (try them in the ease gallery): the object runs past the end and comes back.",
    scene: scene({ kind: "catmull-rom", alpha: 0, tension: -1, keys: row([420, 420, 170, 170, 420, 420], 110, 150) }),
    overlays: ["ghost"],
    ghost: "natural",
  },
  {
    title: "Bad things: a cusp and a loop",
    text: "A smooth Bézier can still draw a point or a knot. In the first segment the handles cross so that the velocity passes through zero half-way: a cusp, where the tangent (and an object oriented along it) turns right round. Pull the handles a little further and the segment crosses itself: a loop, as in the second. Continuity at the joints says nothing about this: it happens inside a segment.",
    scene: scene({ kind: "bezier", keys: [key(150, 450), key(450, 450), key(750, 450)], handles: [[[450, 150], [150, 150]], [[900, 150], [300, 150]]], speed: "constant" }),
    overlays: ["frenet", "polygon"],
  },
  {
    title: "G1 against C1",
    text: "At the middle key the two handles point in opposite directions but have different lengths (Handles at this key: aligned). The curve has one tangent direction there, G1, but its velocity jumps in length: with keyed timing the object changes speed at the key (the outlined badge: the motion's continuity). Select the key and choose mirrored: one length, C1. Choose free and drag a handle: a corner, C0.",
    scene: scene({
      kind: "bezier",
      keys: [key(150, 420), { ...key(480, 260), joint: "aligned" }, key(810, 420)],
      handles: [[[200, 200], [380, 310]], [[680, 160], [760, 200]]],
    }),
    overlays: ["continuity", "polygon"],
  },
  {
    title: "Timing by hand: per-key eases and holds",
    text: "The timing is a track in the graph editor below the stage: the fraction of the path travelled against time. Each key says how to get to the next: eased in and out, held (the object waits, then jumps: the motion is not even continuous there), bouncing out, or straight. Select a key in the graph and pick its interpolation, or pick an ease in the gallery for the selected keys.",
    scene: scene({
      ...WAVE,
      tracks: {
        timing: {
          keys: [
            { time: 0, value: 0, interpolation: "cubic-in-out" },
            { time: 1.5, value: 0.25, interpolation: "hold" },
            { time: 3, value: 0.5, interpolation: "bounce-out" },
            { time: 4.5, value: 0.75, interpolation: "linear" },
            { time: 6, value: 1 },
          ],
        },
      },
    }),
    overlays: ["onion"],
    graph: { active: "timing" },
  },
  {
    title: "The speed graph",
    text: "The graph editor shows the timing's slope as the speed along the path (Speed graph ticked). Drag a key's square up or down: the speed on both sides of that key changes, and with it how far apart the in-betweens are. Alt-drag one side to change it alone. Spacing is timing: close in-betweens are slow, far ones fast. With the onion skin on you can also drag one in-between along the path.",
    scene: scene({
      ...WAVE,
      tracks: {
        timing: {
          keys: [
            { time: 0, value: 0, handles: "free", in: [0, 0], out: [1, 0.05] },
            { time: 3, value: 0.5, handles: "aligned", in: [-1, -0.3], out: [1, 0.3] },
            { time: 6, value: 1, handles: "free", in: [-1, -0.05], out: [0, 0] },
          ],
        },
      },
    }),
    overlays: ["onion"],
    graph: { active: "timing", speed: true },
  },
  {
    title: "Auto-clamped against auto",
    text: "The scale here is a track whose handles are found from the keys. With auto (Bessel's slope from both neighbours) the key at 2 s, on a flat between two equal values and a rise, gets a slope: the curve dips below 1 before it and overshoots 2 after the next key, marked with the amount. Select all the keys (A in the graph) and choose auto-clamped: a key at a flat or an extreme gets slope 0 and nothing overshoots. Monotone (PCHIP) does the same by other means.",
    scene: scene({
      ...WAVE,
      tracks: {
        scale: {
          handles: "auto",
          keys: [{ time: 0, value: 1 }, { time: 2, value: 1 }, { time: 3, value: 2 }, { time: 4, value: 2 }, { time: 6, value: 1 }],
        },
      },
    }),
    overlays: [],
    graph: { active: "scale" },
  },
  {
    title: "Bad things: the twist",
    text: "Interpolating rotations naively turns the long way round. The keys here go from 10° to 350°: per key, the playground takes the shorter arc (20°, through 0°), but this rotation track interpolates the raw numbers, so the object spins 340° the other way on the first stretch, then wobbles back. In 3D the same happens when quaternions are interpolated component by component: the view below the plots shows it (naive lerp flips where slerp and the quaternion spline turn smoothly). Choose Use the keys' values in the graph to go back to the shorter arcs.",
    scene: scene({
      kind: "catmull-rom",
      alpha: 0.5,
      orient: "fixed",
      keys: row([300, 300, 300, 300], 180, 200).map((k, i) => ({ ...k, angle: [10, 350, 10, 350][i] * (Math.PI / 180) })),
      tracks: {
        rotation: {
          keys: [
            { time: 0, value: (10 * Math.PI) / 180, interpolation: "linear" },
            { time: 2, value: (350 * Math.PI) / 180, interpolation: "linear" },
            { time: 4, value: (10 * Math.PI) / 180, interpolation: "linear" },
            { time: 6, value: (350 * Math.PI) / 180 },
          ],
        },
      },
    }),
    overlays: ["onion"],
    graph: { active: "rotation" },
  },
];

/** The step index a `#tour=N` address names (N counted from 1), `NaN` for a step that is
 *  not one, `null` when the address names none. */
export function stepOfHash(hash) {
  const m = /^#tour=(.*)$/.exec(hash);
  if (!m) return null;
  const n = /^[1-9]\d{0,5}$/.test(m[1]) ? Number(m[1]) : NaN;
  return n >= 1 && n <= STEPS.length ? n - 1 : NaN;
}

export class Tour {
  /**
   * `start(scene)` commits the first step's scene when the tour begins (main keeps the
   * saved scene for Recover first, so a reload mid-tour loses nothing); later steps are
   * plain commits.
   */
  constructor(store, overlays, els, onOverlays, start = (scene) => store.commit(scene)) {
    this.store = store;
    this.start = start;
    this.overlays = overlays;
    this.els = els; // { title, text, step, prev, next, start, leave, link }
    this.onOverlays = onOverlays;
    this.index = -1;
    /** The scene and overlays from before the tour started, which leaving brings back. */
    this.before = null;
    els.prev.addEventListener("click", () => this.go(this.index - 1));
    els.next.addEventListener("click", () => this.go(this.index + 1));
    els.start.addEventListener("click", () => this.go(0));
    els.leave.addEventListener("click", () => this.leave());
    this.render();
  }

  /** Step `i`, its scene committed by `commit` (an undoable edit); false when refused. */
  go(i, commit = this.index < 0 ? this.start : (scene) => this.store.commit(scene)) {
    if (i < 0 || i >= STEPS.length) return false;
    const step = STEPS[i];
    const show = this.overlays.show;
    const before = this.index < 0 ? { scene: structuredClone(this.store.scene), on: { ...show.on }, ghost: show.ghost } : this.before;
    if (!commit(structuredClone(step.scene))) return false;
    this.before = before;
    this.index = i;
    for (const o of Object.keys(show.on)) show.on[o] = step.overlays.includes(o);
    if (step.ghost) show.ghost = step.ghost;
    this.store.playing = true;
    this.onOverlays(step);
    this.render();
    return true;
  }

  /** Back to the scene and overlays from before the tour, as one undoable edit (and the
   *  graph editor to its timing). */
  leave() {
    if (this.index < 0) return;
    const { scene, on, ghost } = this.before;
    if (!this.store.commit(structuredClone(scene))) return;
    Object.assign(this.overlays.show.on, on);
    this.overlays.show.ghost = ghost;
    this.index = -1;
    this.before = null;
    this.onOverlays();
    this.render();
  }

  render() {
    const { els, index } = this;
    const step = STEPS[index];
    els.title.textContent = step ? step.title : "A guided tour";
    els.text.textContent = step ? step.text : `${STEPS.length} short steps through the ideas, each with its own scene.`;
    els.step.textContent = step ? `step ${index + 1} of ${STEPS.length}` : "";
    els.prev.disabled = index <= 0;
    els.next.disabled = index < 0 || index >= STEPS.length - 1;
    els.start.hidden = index >= 0;
    els.leave.hidden = index < 0;
    els.link.hidden = index < 0;
    els.link.href = `#tour=${index + 1}`;
  }
}
