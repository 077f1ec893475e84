// The playground: wires the core, the store, the stage, the timeline and the panel, and
// draws one frame per animation frame from the state.
import { loadCore } from "./core.js";
import { View } from "./view.js";
import { palette, strokeCurve, drawHandles, drawKeys, drawObject } from "./draw.js";
import { defaultScene } from "./scene.js";
import { Store } from "./store.js";
import { Editor } from "./editor.js";
import { Timeline } from "./timeline.js";
import { Controls } from "./controls.js";
import * as storage from "./storage.js";
import { Overlays } from "./overlays.js";
import { Plots } from "./plots.js";
import { Tour } from "./tour.js";
import { View3D } from "./view3d.js";

const $ = (id) => document.getElementById(id);
const status = $("status");

function report(message, error = true) {
  status.textContent = message;
  status.className = error ? "error" : "";
}

/** The scene to open with: the share link's, else the saved one, else the default. */
function initialScene(validate) {
  try {
    const fromHash = storage.sceneFromHash(location.hash, validate);
    if (fromHash) return { scene: fromHash, note: "Opened the scene from the link." };
  } catch (e) {
    return { scene: defaultScene(), note: `The link's scene could not be read (${e.message}); showing the default scene.`, error: true };
  }
  try {
    const saved = storage.load(validate);
    if (saved) return { scene: saved, note: "" };
  } catch (e) {
    return { scene: defaultScene(), note: `The saved scene could not be read (${e.message}); showing the default scene.`, error: true };
  }
  return { scene: defaultScene(), note: "" };
}

async function boot() {
  const core = await loadCore();
  const validate = (spec) => new core.Animation(spec).free();
  const start = initialScene(validate);
  const store = new Store(core, start.scene);
  if (start.note) report(start.note, !!start.error);
  if (start.error) storage.save(store.scene); // replace the broken entry

  const view = new View($("stage"));
  const clock = window.inbetweenClock ?? { now: () => performance.now() };
  const overlays = new Overlays(store);
  const plots = new Plots(store, { blend: $("plot-blend"), motion: $("plot-motion"), ease: $("plot-ease") });
  const view3d = new View3D(store, $("view3d"));
  const app = { core, store, view, frames: 0, object: null, frameMs: [], clock, overlays, plots, view3d };
  window.inbetween = app; // for the console and the end-to-end tests

  const controls = new Controls(store, $);
  const timeline = new Timeline(store, {
    play: $("play"),
    track: $("track"),
    playhead: $("playhead"),
    marks: $("marks"),
    readout: $("readout"),
  });
  new Editor(store, view, { onSelect: () => controls.render() });
  const syncOverlays = bindMathematics(overlays, view, $);
  app.tour = new Tour(store, overlays, {
    title: $("tour-title"),
    text: $("tour-text"),
    step: $("tour-step"),
    prev: $("tour-prev"),
    next: $("tour-next"),
    start: $("tour-start"),
  }, syncOverlays);
  store.on("change", () => {
    plots.update();
    view3d.update();
    controls.render();
    if (status.classList.contains("error")) report("", false);
  });
  store.on("error", (e) => report(e.message));

  $("undo").addEventListener("click", () => store.undo());
  $("redo").addEventListener("click", () => store.redo());
  $("reset").addEventListener("click", () => {
    store.commit(defaultScene());
    report("Reset to the default scene (Undo brings yours back).", false);
  });
  $("export").addEventListener("click", () => storage.download("scene.json", storage.sceneText(store.scene)));
  $("export-svg").addEventListener("click", () => {
    // The path data comes from the core: letters, spaces and numbers only.
    const d = store.curve.toSvgPath();
    const svg = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 960 600">\n` +
      `  <path d="${d}" fill="none" stroke="#2458d6" stroke-width="3"/>\n</svg>\n`;
    storage.download("curve.svg", svg, "image/svg+xml");
  });
  $("import").addEventListener("change", async (e) => {
    const file = e.target.files[0];
    e.target.value = "";
    if (!file) return;
    try {
      if (file.size > storage.MAX_FILE_BYTES) throw new Error(`scene: larger than ${storage.MAX_FILE_BYTES / 1024} KB`);
      const scene = storage.parseScene(await file.text(), validate);
      if (store.commit(scene)) report(`Imported ${file.name}.`, false);
    } catch (err) {
      report(`Import failed, the scene is unchanged: ${err.message}`);
    }
  });
  $("share").addEventListener("click", async () => {
    const url = storage.shareUrl(store.scene);
    $("share-url").value = url;
    history.replaceState(null, "", url);
    try {
      await navigator.clipboard.writeText(url);
      report("Link copied.", false);
    } catch {
      report("Link ready below.", false);
    }
  });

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
  let anchor = clock.now();
  let base = store.time;
  function frame() {
    const now = clock.now();
    if (store.playing) store.time = base + (now - anchor) / 1000;
    else {
      base = store.time;
      anchor = now;
    }
    const t0 = performance.now();
    const colors = palette();
    draw(app, colors);
    timeline.render();
    plots.draw(colors);
    view3d.draw(colors);
    $("flatten-count").textContent = String(overlays.stats.flatten);
    $("tolerance-count").textContent = String(overlays.stats.tolerance);
    app.frameMs.push(performance.now() - t0 + store.pendingMs);
    store.pendingMs = 0;
    if (app.frameMs.length > 600) app.frameMs.shift();
    app.frames++;
    app.firstFrameMs ??= performance.now(); // since navigation: the first drawn frame
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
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
    tip.textContent = `joint ${b.joint}: ${b.class}\njump in Q: ${b.position.toExponential(2)}\n` +
      `in dQ/dt: ${b.first.toExponential(2)}\nin d²Q/dt²: ${b.second.toExponential(2)}`;
    tip.style.left = `${e.clientX + 14}px`;
    tip.style.top = `${e.clientY + 14}px`;
  });
  view.canvas.addEventListener("pointerleave", () => (tip.hidden = true));
  return sync;
}

/** One frame of the stage, from the state. */
function draw(app, colors) {
  const { store, view } = app;
  view.resize();
  view.begin();
  const ctx = view.ctx;
  app.overlays.draw(ctx, view, colors, "under");
  drawHandles(ctx, store.scene, view, colors);
  strokeCurve(ctx, store.curve, view, { style: colors.curve });
  app.overlays.draw(ctx, view, colors, "over");
  drawKeys(ctx, store.scene, view, store.selected, colors);
  const [x, y, angle] = store.animation.stateView(store.time);
  const scale = store.animation.channelsAt(store.time).scale ?? 1;
  drawObject(ctx, x, y, angle, scale, view, colors.object);
  app.object = { x, y, angle, scale, time: store.time };
}

boot().catch((e) => report(`inbetween could not start: ${e.message}`));
