// The playground: wires the core, the store, the stage, the timeline and the panel, and
// draws one frame per animation frame from the state.
import { loadCore } from "./core.js";
import { View, WORLD, canvasMessage } from "./view.js";
import { palette, strokeCurve, drawHandles, drawKeys, drawObjectAt, drawGrid } from "./draw.js";
import { defaultScene } from "./scene.js";
import { Store } from "./store.js";
import { Editor } from "./editor.js";
import { Timeline } from "./timeline.js";
import { Controls, fitFields } from "./controls.js";
import * as storage from "./storage.js";
import { Overlays } from "./overlays.js";
import { Plots } from "./plots.js";
import { Tour, STEPS, stepOfHash } from "./tour.js";
import { View3D } from "./view3d.js";
import { exportMenu } from "./exports.js";
import { firstRunHint } from "./hint.js";
import { MatrixTable } from "./matrix.js";
import { bindZoom } from "./zoom.js";
import { Graph } from "./graph.js";

const $ = (id) => document.getElementById(id);
const status = $("status");

const UNSAVED = "Not saved: the browser's storage is full or blocked. Your scene stays on this page " +
  "(Export JSON keeps it); saving is tried again at every edit and every 5 s.";

/** Whether the last save failed: every message then says so too, until one succeeds. */
let unsaved = false;
/** The page's store, once made; and its change count when #status was last written. */
let current = null;
let reportedAt = 0;

/**
 * Write #status. A message lasts until the next change of the scene (an edit, an undo, a
 * redo, a drag), which clears it unless it was written during that change (as "Saved
 * again." is, inside the store's set, before its "change"); "Not saved" is written again at
 * every change while it holds.
 */
function report(message, error = true) {
  if (unsaved && message !== UNSAVED) [message, error] = [`${UNSAVED} ${message}`.trim(), true];
  status.textContent = message;
  status.className = error ? "error" : "";
  reportedAt = current?.changes ?? 0;
}

/** A message and the notes of the values brought into their fields' ranges (fitFields). */
const withNotes = (message, notes) => (notes.length ? `${message} ${notes.join("; ")}.` : message);

/**
 * The scene the page opens with: the saved one, else the default. A saved entry that cannot
 * be read is moved to the recovery slot first, so nothing the person made is overwritten.
 */
function savedScene(validate) {
  try {
    const loaded = storage.load(validate);
    if (!loaded) return { scene: defaultScene(), saved: false };
    const { scene, notes } = fitFields(loaded);
    if (!notes.length) return { scene, saved: true };
    // Notes that changed nothing (keys beyond the board, kept as they are) are told, not a
    // reason to save again.
    if (JSON.stringify(scene) === JSON.stringify(loaded)) return { scene, saved: true, note: withNotes("The saved scene:", notes), info: true };
    const note = withNotes("The saved scene had values its fields cannot show (saved as shown at your next edit):", notes);
    return { scene, saved: false, note };
  } catch (e) {
    const problem = `The saved scene could not be read (${e.message}); showing the default scene.`;
    if (storage.keepForRecovery(e.text, "unreadable")) {
      return { scene: defaultScene(), saved: false, note: `${problem} Its text is kept: Recover offers it as a file.` };
    }
    // The slot refused it: the entry stays saved, and no save replaces it until the slot takes it.
    const note = `${problem} Storage is full, so its text stays saved as it is, and nothing is ` +
      "saved over it until storage has room to keep it for Recover.";
    return { scene: defaultScene(), saved: false, note, unkept: e.text };
  }
}

async function boot() {
  const core = await loadCore();
  const validate = (spec) => new core.Animation(spec).free();
  const start = savedScene(validate);
  const saveState = $("save-state");
  let recovery = null; // the Recover button, bound below
  const autosave = new storage.Autosave((saved, recovered) => {
    saveState.textContent = saved ? "saved" : "not saved";
    saveState.className = saved ? "" : "error";
    unsaved = !saved;
    if (!saved) report(UNSAVED);
    else if (recovered) report("Saved again.", false);
    if (saved) recovery?.saved();
  });
  if (start.unkept) autosave.protect(start.unkept, "unreadable");
  const store = new Store(core, start.scene, { autosave });
  current = store;
  saveState.textContent = start.saved ? "saved" : "not saved yet";
  if (start.note) report(start.note, !start.info);

  const view = new View($("stage"));
  const clock = window.inbetweenClock ?? { now: () => performance.now() };
  const overlays = new Overlays(store);

  const view3d = new View3D(store, $("view3d"));
  const matrix = new MatrixTable(store, view, { caption: $("tmg-caption"), T: $("tmg-T"), M: $("tmg-M"), G: $("tmg-G"), Q: $("tmg-Q") });
  const plots = new Plots(store, { blend: $("plot-blend"), motion: $("plot-motion"), ease: $("plot-ease") }, () => matrix.focus());
  const app = { core, store, view, frames: 0, object: null, frameMs: [], clock, overlays, plots, view3d, matrix };
  window.inbetween = app; // for the console and the end-to-end tests

  const controls = new Controls(store, $);
  const timeline = new Timeline(store, {
    play: $("play"),
    track: $("track"),
    playhead: $("playhead"),
    marks: $("marks"),
    readout: $("readout"),
  });
  app.editor = new Editor(store, view, {
    onSelect: () => controls.render(),
    inbetweenAt: (sx, sy, radius) => overlays.inbetweenAt(view, sx, sy, radius),
    snapping: () => $("grid").checked,
  });
  const g = (name) => $(`graph-${name}`);
  app.graph = new Graph(store, {
    canvas: $("graph"), channels: g("channels"), speed: g("speed"), compare: g("compare"), fit: g("fit"),
    interpolation: g("interpolation"), handles: g("handles"), tcb: g("tcb"),
    tension: g("tension"), continuity: g("continuity"), bias: g("bias"),
    match: g("match"), delete: g("delete"), remove: g("remove"), add: g("add"), addName: g("add-name"), readout: g("readout"), legend: g("legend"),
  });
  controls.easeTarget = (ease) => app.graph.applyEase(ease);
  const zoom = bindZoom(store, view, { fit: $("zoom-fit"), board: $("zoom-board"), zoomIn: $("zoom-in"), zoomOut: $("zoom-out") },
    { cancelGesture: () => app.editor.cancel() });
  app.zoom = zoom;
  /** A scene just opened (a file, a link, Recover, Reset, a tour step): nothing of the old
   *  one stays selected, and the view shows it. */
  const opened = () => {
    store.selected = -1;
    controls.render();
    zoom.arrive();
  };
  const syncOverlays = bindMathematics(overlays, view, $);
  app.tour = new Tour(store, overlays, {
    title: $("tour-title"),
    text: $("tour-text"),
    step: $("tour-step"),
    prev: $("tour-prev"),
    next: $("tour-next"),
    start: $("tour-start"),
    leave: $("tour-leave"),
    link: $("tour-link"),
  }, (step) => {
    syncOverlays();
    app.graph.show(step?.graph ?? {});
    opened(); // a tour step, or the scene Leave brings back
  }, (scene) => {
    const message = commitDisplacing(scene, "Started the tour.", "tour");
    if (message) report(viaLeave(message), false);
    return message !== null;
  });
  store.on("change", () => {
    plots.update();
    view3d.update();
    controls.render();
    if (!autosave.saved) report(UNSAVED);
    else if (reportedAt < store.changes) report("", false); // said before this change: stale
    $("share-url").value = ""; // a link made before this change would share the scene as it was
  });
  firstRunHint(store, $("hint"));
  store.on("notice", (message) => report(message));
  store.on("error", (e) => {
    controls.render(); // every control shows the state in force again
    report(e.message);
  });

  $("undo").addEventListener("click", () => store.undo());
  $("redo").addEventListener("click", () => store.redo());
  $("reset").addEventListener("click", () => {
    store.commit(defaultScene());
    opened();
    report("Reset to the default scene (Undo brings yours back).", false);
  });
  const exported = () => ({ scene: store.scene, curve: store.curve, animation: store.animation, sceneText: storage.sceneText });
  exportMenu($("export-menu"), exported, storage.download, report);
  $("import").addEventListener("change", async (e) => {
    const file = e.target.files[0];
    e.target.value = "";
    if (!file) return;
    try {
      if (file.size > storage.MAX_SCENE_BYTES) throw new Error(`scene: larger than ${storage.MAX_SCENE_BYTES / 1024} KB`);
      const { scene, notes } = fitFields(storage.parseScene(await file.text(), validate));
      if (store.commit(scene)) {
        opened();
        report(withNotes(`Imported ${file.name} (Undo brings back the scene you had).`, notes), notes.length > 0);
      }
    } catch (err) {
      report(`Import failed, the scene is unchanged: ${err.message}`);
    }
  });
  $("share").addEventListener("click", async () => {
    // The link is offered, not followed: the address stays as it is (links are read once).
    const url = storage.shareUrl(store.scene);
    $("share-url").value = url;
    try {
      await navigator.clipboard.writeText(url);
      report("Link copied.", false);
    } catch {
      report("Link ready below.", false);
    }
  });
  recovery = bindRecovery(store, autosave, validate, report, () => opened());
  autosave.onRecovery = (reason) => {
    recovery.render();
    if (reason === "other tab") report("The scene another tab saved is kept: Recover brings it back.", false);
  };
  window.addEventListener("storage", (e) => {
    if (e.key === storage.RECOVERY_KEY) recovery.render();
    if (e.key === storage.STORAGE_KEY && e.newValue !== null && e.newValue !== autosave.known) {
      report("Another tab saved its scene. This tab keeps its own on screen; at your next edit " +
        "here the other tab's is kept for Recover.", false);
    }
  });

  /**
   * `scene` committed as an address's: the saved scene is kept for Recover before the new
   * one is saved over it (the autosave does it, and saves nothing over it while the recovery
   * slot refuses it). The message to give, or null when the commit was refused.
   */
  const commitDisplacing = (scene, opened, reason = "link") => {
    const before = storage.savedText();
    const displaces = before !== null && JSON.stringify(scene) !== JSON.stringify(store.scene);
    const guard = autosave.guard;
    if (displaces) autosave.protect(before, reason);
    if (!store.commit(scene)) {
      autosave.guard = guard;
      return null;
    }
    recovery.render();
    if (displaces && storage.recovery()?.text === before) return `${opened} Undo (or Recover) brings back the scene you had.`;
    if (displaces) {
      return `${opened.slice(0, -1)}; it is not saved, so the scene you had stays saved ` +
        "(Undo brings it back). The link's scene is saved once storage has room to keep yours for Recover.";
    }
    return `${opened} Undo brings back the scene you had.`;
  };

  /** commitDisplacing's message for a tour's first step: Leave the tour is the way back. */
  const viaLeave = (m) => m.replace("(Undo brings it back)", "(Leave the tour, or Undo, brings it back)")
    .replace("Undo (or Recover) brings", "Leave the tour (or Undo, or Recover) brings")
    .replace(". Undo brings", ". Leave the tour (or Undo) brings");

  /** A scene or a tour step in the address: read once, then cleared from it; opening it is
   *  one undoable edit. */
  const openLink = () => {
    const hash = location.hash;
    const step = stepOfHash(hash);
    if (!storage.hasScene(hash) && step === null) return;
    history.replaceState(null, "", location.pathname + location.search);
    if (step !== null) {
      if (Number.isNaN(step)) {
        return report(`The link's tour step (${hash.slice(6, 40)}) is not one of 1 to ${STEPS.length}; the scene you had is unchanged.`);
      }
      const opened = `Opened step ${step + 1} of the tour from the link.`;
      let message = null;
      if (app.tour.index >= 0) {
        // Already in the tour: the scene it displaces is a tour step's, and what Recover
        // holds (the scene from before the tour) stays.
        app.tour.go(step, (scene) => store.commit(scene) && (message = `${opened} Leave the tour brings back the scene you had before it.`) !== null);
      } else {
        app.tour.go(step, (scene) => (message = commitDisplacing(scene, opened)) !== null);
        message &&= viaLeave(message);
      }
      if (message) report(message, false);
      return;
    }
    let scene, notes;
    try {
      ({ scene, notes } = fitFields(storage.sceneFromHash(hash, validate)));
    } catch (e) {
      return report(`The link's scene could not be read (${e.message}); the scene you had is unchanged.`);
    }
    const message = commitDisplacing(scene, "Opened the scene from the link.");
    if (message) opened();
    if (message) report(withNotes(message, notes), notes.length > 0);
  };
  openLink();
  window.addEventListener("hashchange", openLink);

  document.addEventListener("keydown", (e) => {
    const mod = e.ctrlKey || e.metaKey;
    if (mod && (e.key === "z" || e.key === "Z")) {
      e.shiftKey ? store.redo() : store.undo();
      e.preventDefault();
    } else if (mod && e.key === "y") {
      store.redo();
      e.preventDefault();
    } else if (e.key === " " && !e.target.closest("input, select, button, textarea, summary")) {
      timeline.toggle();
      e.preventDefault();
    }
  });

  controls.render();

  // Time follows the clock from an anchor, so that long runs do not accumulate rounding.
  // Paused, or moved by something else (a scrub, Play from the end), it re-anchors there.
  let anchor = clock.now();
  let base = store.time;
  let shown = store.time;
  function frame() {
    requestAnimationFrame(frame); // first: nothing below can stop the loop
    const now = clock.now();
    if (!store.playing || store.time !== shown) {
      base = store.time;
      anchor = now;
    } else store.time = base + (now - anchor) / 1000;
    if (store.playing && store.scene.loop === "once" && store.time >= store.scene.duration) {
      store.time = store.scene.duration; // the end of a single run: Play starts it again
      store.playing = false;
    }
    shown = store.time;
    const t0 = performance.now();
    // Each part draws on its own: one that throws shows its message in place, the rest draw.
    const errors = {};
    /** Run one part of the frame; returns its error message, or null when it drew. */
    const part = (name, f) => {
      try {
        f();
        return null;
      } catch (e) {
        return (errors[name] = String(e?.message ?? e));
      }
    };
    const colors = palette();
    draw(app, colors, part);
    part("timeline", () => timeline.render());
    const graphError = part("graph editor", () => app.graph.draw(colors));
    if (graphError) canvasMessage($("graph"), `graph editor: ${graphError}`, colors.key);
    plots.draw(colors, part);
    const tmg = part("T·M·G table", () => matrix.draw());
    if (tmg) $("tmg-caption").textContent = tmg;
    part("3D view", () => view3d.draw(colors));
    $("flatten-count").textContent = String(overlays.stats.flatten);
    $("tolerance-count").textContent = String(overlays.stats.tolerance);
    app.drawErrors = errors;
    app.frameMs.push(performance.now() - t0 + store.pendingMs);
    store.pendingMs = 0;
    if (app.frameMs.length > 600) app.frameMs.shift();
    app.frames++;
    app.firstFrameMs ??= performance.now(); // since navigation: the first drawn frame
  }
  requestAnimationFrame(frame);
}

/**
 * The Recover button: shown while the recovery slot holds a scene that something other than
 * an edit displaced. A readable one comes back as an undoable edit; any other is a download.
 *
 * The rule that keeps it: the recovered text is always in the slot or in the saved entry.
 * Recover empties the slot only once the recovered scene is saved; Undo back past a Recover
 * puts its text in the slot again (kept for Recover across reloads), and Redo of the Recover
 * empties it again once saved. An edit made there drops the Redo, and the slot stays full.
 */
function bindRecovery(store, autosave, validate, report, arrive) {
  const button = $("recover");
  const dismiss = $("recover-dismiss");
  const readable = (r) => {
    try {
      return fitFields(storage.parseScene(r.text, validate));
    } catch {
      return null;
    }
  };
  /**
   * The Recovers in this page's history: `r` the slot as recovered, `ahead` the undoable
   * changes made since (-1: undone past it, -2: one more, …), `owed` while its text is to be
   * put back in the slot (until storage takes it), `clear` when the slot may be emptied of it
   * (just recovered or redone: emptied if it was saved, else it stays offered).
   */
  let marks = [];
  /** Put back the texts owed to the slot, empty it of those saved: after each change and save. */
  const settle = () => {
    for (const m of marks) {
      if (m.owed) m.owed = !storage.keepForRecovery(m.r.text, m.r.reason, m.r.at);
      else if (m.clear) {
        if (autosave.saved && storage.recovery()?.text === m.r.text) storage.clearRecovery();
        m.clear = false;
      }
    }
    render();
  };
  store.on("change", (how) => {
    if (how === "drag" || !marks.length) return;
    let back = null; // the Recover this Undo went back past
    const past = store.history.past.length;
    marks = marks.filter((m) => {
      if (how === "edit") {
        if (m.ahead < 0) return m.owed; // its Redo is gone: the slot keeps (or is owed) its text
        m.ahead++;
        return m.ahead < past; // beyond the history's reach, it can no longer be undone past
      }
      m.ahead += how === "undo" ? -1 : 1;
      if (how === "undo" && m.ahead === -1) [m.owed, m.clear, back] = [true, false, m];
      if (how === "redo" && m.ahead === 0) [m.owed, m.clear] = [false, true];
      return true;
    });
    settle();
    if (back) {
      report(back.owed ? "Undone; the recovered scene goes back to Recover once storage has room for it."
        : "Undone; Recover offers the recovered scene again.", false);
    }
  });
  const render = () => {
    const r = storage.recovery();
    button.hidden = dismiss.hidden = !r;
    if (!r) return;
    const labels = {
      link: "Recover the scene from before the link",
      tour: "Recover the scene from before the tour",
      "other tab": "Recover the scene another tab saved",
    };
    button.textContent = readable(r) ? labels[r.reason] ?? "Recover the saved scene" : "Download the unreadable saved scene";
  };
  button.addEventListener("click", () => {
    const r = storage.recovery();
    if (!r) return render();
    const read = readable(r);
    if (!read) return storage.download("inbetween-recovered.json", r.text);
    if (store.commit(read.scene)) {
      arrive();
      marks.push({ r, ahead: 0, owed: false, clear: true });
      settle();
      const kept = storage.recovery() ? " It is not saved yet, so Recover still offers it too." : "";
      report(withNotes(`Recovered the earlier scene (Undo brings back the one you had).${kept}`, read.notes), read.notes.length > 0);
    }
    render();
  });
  dismiss.addEventListener("click", () => {
    storage.clearRecovery();
    marks = marks.filter((m) => m.ahead >= 0); // forgotten, as asked
    render();
  });
  render();
  return { render, saved: settle };
}

/** The Mathematics panel: overlay toggles and their parameters, and the joint tooltips. */
function bindMathematics(overlays, view, $) {
  const show = overlays.show;
  const sync = () => {
    for (const el of document.querySelectorAll("[data-when]")) el.hidden = !show.on[el.dataset.when];
    for (const box of document.querySelectorAll("[data-overlay]")) box.checked = show.on[box.dataset.overlay];
    $("ghost-kind").value = show.ghost;
  };
  for (const box of document.querySelectorAll("[data-overlay]")) {
    box.addEventListener("change", () => {
      show.on[box.dataset.overlay] = box.checked;
      sync();
    });
  }
  $("u").addEventListener("input", (e) => {
    show.u = Number(e.target.value);
    $("u-value").textContent = show.u.toFixed(3);
  });
  $("eps").addEventListener("input", (e) => {
    show.epsilon = 10 ** Number(e.target.value);
    $("eps-value").textContent = show.epsilon.toPrecision(2);
  });
  $("ghost-kind").addEventListener("change", (e) => (show.ghost = e.target.value));
  $("fps").addEventListener("change", (e) => (show.fps = Number(e.target.value)));
  sync();
  const tip = $("tip");
  view.canvas.addEventListener("pointermove", (e) => {
    const r = view.canvas.getBoundingClientRect();
    const b = overlays.badgeAt(view, e.clientX - r.left, e.clientY - r.top);
    tip.hidden = !b;
    if (!b) return;
    tip.textContent = b.inTime
      ? `joint ${b.joint}, passed at ${b.time.toFixed(3)} s: ${b.class} in time\njump in position: ` +
        `${b.position.toExponential(2)}\nin velocity: ${b.velocity.toExponential(2)}\nin acceleration: ${b.acceleration.toExponential(2)}`
      : `joint ${b.joint}: ${b.class}\njump in Q: ${b.position.toExponential(2)}\n` +
        `in dQ/dt: ${b.first.toExponential(2)}\nin d²Q/dt²: ${b.second.toExponential(2)}`;
    tip.style.left = `${e.clientX + 14}px`;
    tip.style.top = `${e.clientY + 14}px`;
  });
  view.canvas.addEventListener("pointerleave", () => (tip.hidden = true));
  return sync;
}

/** One frame of the stage, from the state; `part(name, f)` runs a piece that may fail. */
function draw(app, colors, part) {
  const { store, view } = app;
  view.resize();
  view.begin();
  const ctx = view.ctx;
  const failed = [];
  const piece = (name, f) => {
    ctx.save();
    const message = part(name, f);
    ctx.restore();
    if (message) failed.push(`${name}: ${message}`);
  };
  if (view.zoom !== 1 || view.center.x !== WORLD.width / 2 || view.center.y !== WORLD.height / 2) {
    piece("board", () => {
      // Zoomed or panned: the board's edge, where dragged and added keys stop.
      ctx.strokeStyle = colors.fg;
      ctx.globalAlpha = 0.3;
      ctx.lineWidth = 1 / view.scale;
      ctx.setLineDash([6 / view.scale, 4 / view.scale]);
      ctx.strokeRect(0, 0, WORLD.width, WORLD.height);
    });
  }
  if (document.getElementById("grid").checked) piece("grid", () => drawGrid(ctx, view, colors));
  app.overlays.draw(ctx, view, colors, "under", piece);
  piece("handles", () => drawHandles(ctx, store.scene, view, colors));
  piece("curve", () => strokeCurve(ctx, store.curve, view, { style: colors.curve }));
  app.overlays.draw(ctx, view, colors, "over", piece);
  piece("keys", () => drawKeys(ctx, store.scene, view, store.selected, colors));
  piece("object", () => {
    app.object = { ...drawObjectAt(ctx, store.animation, store.time, view, colors.object), time: store.time };
  });
  // The canvas keeps its transform in single precision: a view this far from the board
  // draws nothing exact (a scene at 1e10, fitted), so it says so rather than show a blank.
  piece("stage", () => {
    const far = Math.max(Math.abs(view.offset.x), Math.abs(view.offset.y));
    if (far <= FAR) return;
    throw new Error(`cannot draw exactly ${Number(far.toPrecision(2))} px from the canvas's origin (single precision); the numbers are kept`);
  });
  if (failed.length) view.message(failed, colors.key);
}

/** Past this many CSS pixels from the canvas's origin, a canvas transform (single
 *  precision, a 24-bit mantissa) places a point less exactly than a pixel. */
const FAR = 1e6;

boot().catch((e) => report(`inbetween could not start: ${e.message}`));
