// <inbetween-player scene="scene.json" controls="play,scrub,kind">: one scene, animated, with
// only the controls its author allows. player.js loads this module (so that a page whose
// inbetween files cannot load still shows why); every player on a page shares the one wasm
// module that core.js loads.
import { loadCore } from "./core.js";
import { View } from "./view.js";
import { strokeCurve, drawKeys, drawObjectAt } from "./draw.js";
import { fromDocument, buildScene, withKind, KIND_NAMES } from "./scene.js";
import { phase } from "./timeline.js";

export const CONTROLS = ["play", "scrub", "kind"];

const STYLE = `
  :host { display: block; position: relative; min-height: 160px; aspect-ratio: 8 / 5; font: 14px system-ui, sans-serif; }
  .wrap { position: absolute; inset: 0; display: flex; flex-direction: column; }
  canvas { flex: 1; min-height: 0; width: 100%; display: block; }
  .bar { display: flex; gap: 0.5rem; align-items: center; padding: 0.3rem; }
  .bar[hidden], [hidden] { display: none; }
  input[type=range] { flex: 1; }
  .error { color: #c93a24; padding: 0.5rem; white-space: pre-line; }
`;

export class InbetweenPlayer extends HTMLElement {
  static observedAttributes = ["scene", "controls"];

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open" });
    // A constructed stylesheet: the page's CSP allows no inline styles.
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(STYLE);
    root.adoptedStyleSheets = [sheet];
    const el = (tag, attrs = {}, ...children) => {
      const e = document.createElement(tag);
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
      e.append(...children);
      return e;
    };
    root.append(
      el("div", { class: "wrap" },
        el("canvas", { part: "stage" }),
        el("div", { class: "bar", part: "controls" },
          el("button", { type: "button", "data-control": "play" }, "Pause"),
          el("input", { type: "range", "data-control": "scrub", min: "0", max: "1", step: "0.001", "aria-label": "time" }),
          el("select", { "data-control": "kind", "aria-label": "kind" })),
        el("p", { class: "error", hidden: "" })),
    );
    this.$ = (sel) => root.querySelector(sel);
    for (const k of KIND_NAMES) {
      const o = document.createElement("option");
      o.value = o.textContent = k;
      this.$("select").append(o);
    }
    this.playing = true;
    this.time = 0;
    this.$("[data-control=play]").addEventListener("click", () => (this.playing = !this.playing));
    this.$("[data-control=scrub]").addEventListener("input", (e) => {
      this.playing = false;
      this.time = Number(e.target.value) * (this.scene?.duration ?? 1);
    });
    this.$("select").addEventListener("change", (e) => {
      try {
        this.setScene(withKind(this.scene, e.target.value, this.core));
      } catch (err) {
        this.fail("scene", `kind ${e.target.value}: ${err.message}`);
      }
      this.$("select").value = this.scene?.kind ?? "";
    });
    /** The messages shown inside the player, by source: controls, scene, start. */
    this.errors = {};
    /** Counts scene requests: only the latest may land. */
    this.requests = 0;
  }

  async connectedCallback() {
    try {
      this.core ??= await loadCore();
    } catch (e) {
      return this.fail("start", `inbetween could not start: ${e.message}`);
    }
    this.view = new View(this.$("canvas"));
    this.applyControls();
    if (!this.scene && this.getAttribute("scene")) await this.loadUrl(this.getAttribute("scene"));
    if (this.frameLoop) return; // moved in the document: one loop is enough
    this.frameLoop = true;
    let last = performance.now();
    const frame = (now) => {
      if (!this.isConnected) {
        this.frameLoop = false;
        return;
      }
      if (this.playing) this.time += (now - last) / 1000;
      last = now;
      this.draw();
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  attributeChangedCallback(name, old, value) {
    if (!this.core || old === value) return;
    if (name === "controls") this.applyControls();
    if (name === "scene" && value) this.loadUrl(value);
  }

  /** Show (or, with null, clear) the error of `source` inside the player, as text. */
  fail(source, message) {
    this.errors[source] = message;
    const shown = Object.values(this.errors).filter(Boolean);
    const p = this.$(".error");
    p.textContent = shown.join("\n");
    p.hidden = !shown.length;
  }

  /** The `controls` attribute: a comma-separated subset of CONTROLS (default: play,scrub). */
  applyControls() {
    const raw = this.getAttribute("controls") ?? "play,scrub";
    const wanted = raw.split(",").map((s) => s.trim()).filter(Boolean);
    const unknown = wanted.filter((c) => !CONTROLS.includes(c));
    this.fail("controls", unknown.length ? `controls: unknown ${unknown.join(", ")}; expected some of ${CONTROLS.join(", ")}` : null);
    for (const el of this.shadowRoot.querySelectorAll("[data-control]")) el.hidden = !wanted.includes(el.dataset.control);
    // No controls for a scene that is not there.
    this.$(".bar").hidden = !this.scene || !wanted.some((c) => CONTROLS.includes(c));
  }

  /** Fetch a scene document and show it, unless a later request has been made meanwhile. */
  async loadUrl(url) {
    const request = ++this.requests;
    try {
      const res = await fetch(new URL(url, document.baseURI));
      if (!res.ok) throw new Error(`scene: ${url} answered ${res.status}`);
      const text = await res.text();
      if (request !== this.requests) return;
      let doc;
      try {
        doc = JSON.parse(text);
      } catch {
        throw new Error(`scene: ${url} is not JSON`);
      }
      await this.load(doc, request);
    } catch (e) {
      if (request === this.requests) this.fail("scene", e.message);
    }
  }

  /** Show a scene document ({ format, version, animation }); callable before the wasm is in. */
  async load(doc, request = ++this.requests) {
    try {
      this.core ??= await loadCore();
    } catch (e) {
      return this.fail("start", `inbetween could not start: ${e.message}`);
    }
    if (request !== this.requests) return;
    const validate = (spec) => new this.core.Animation(spec).free();
    try {
      this.setScene(fromDocument(doc, validate));
    } catch (e) {
      this.fail("scene", e.message);
    }
  }

  /** Show `scene`; throws (and keeps the one shown) when the core rejects it. */
  setScene(scene) {
    const { animation, curve } = buildScene(this.core, scene);
    this.animation?.free();
    this.curve?.free();
    Object.assign(this, { scene, animation, curve });
    this.$("select").value = scene.kind;
    this.fail("scene", null);
    this.applyControls();
  }

  draw() {
    const { view, scene } = this;
    if (!view || !scene) return;
    const css = getComputedStyle(this);
    const color = (name, fallback) => css.getPropertyValue(name).trim() || fallback;
    const colors = { curve: color("--curve", "#2458d6"), key: color("--key", "#c93a24"), select: "#d98a00" };
    view.resize();
    view.begin();
    strokeCurve(view.ctx, this.curve, view, { style: colors.curve });
    drawKeys(view.ctx, scene, view, -1, colors);
    const { x, y } = drawObjectAt(view.ctx, this.animation, this.time, view, color("--object", "#0b7f57"));
    this.state = { x, y, time: this.time };
    const scrub = this.$("[data-control=scrub]");
    if (this.playing) scrub.value = String(phase(scene, this.time) / scene.duration);
    this.$("[data-control=play]").textContent = this.playing ? "Pause" : "Play";
  }
}

if (!customElements.get("inbetween-player")) customElements.define("inbetween-player", InbetweenPlayer);
