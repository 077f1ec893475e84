// The playground: load the core, build the scene's curve, draw and animate it.
import { loadCore } from "./core.js";
import { View } from "./view.js";
import { strokeCurve, drawKeys, drawObject } from "./draw.js";
import { DEFAULT_SCENE } from "./scene.js";

const status = document.getElementById("status");

function report(error) {
  status.textContent = String(error.message ?? error);
  status.className = "error";
}

async function boot() {
  const core = await loadCore();
  const view = new View(document.getElementById("stage"));
  const scene = structuredClone(DEFAULT_SCENE);
  const curve = new core.Curve(scene.path);
  const app = { core, view, scene, curve, frames: 0, object: null };
  window.inbetween = app; // for the console and the e2e tests

  const start = performance.now();
  function frame(now) {
    view.resize();
    view.begin();
    strokeCurve(view.ctx, curve);
    drawKeys(view.ctx, scene.points ?? scene.path.points);
    const u = ((now - start) / 1000 / scene.duration) % 1;
    const [x, y] = curve.pointAt(u);
    const [dx, dy] = curve.derivativeAt(u, 1);
    drawObject(view.ctx, x, y, Math.atan2(dy, dx));
    app.object = { u, x, y };
    app.frames++;
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}

boot().catch(report);
