// <inbetween-player scene="scene.json" controls="play,scrub,kind">: one scene, animated, with
// only the controls its author allows, the overlays of the playground it asks for, and keys
// a student may drag when `editable`. player.js loads this module (so that a page whose
// inbetween files cannot load still shows why); every player on a page shares the one wasm
// module that core.js loads. Its attributes are read by player-options.js.
import { loadCore } from "./core.js";
import { View, WORLD, isOnBoard } from "./view.js";
import { strokeCurve, drawKeys, drawHandles, drawObjectAt } from "./draw.js";
import { fromDocument, toDocument, buildScene, withKind, KIND_NAMES } from "./scene.js";
import { moveKey } from "./edits.js";
import { Overlays } from "./overlays.js";
import { STEPS } from "./tour.js";
import { phase } from "./timeline.js";
import { ATTRIBUTES, CONTROLS, readOptions } from "./player-options.js";
import { checkScene, describe, measured } from "./task.js";
import { shareUrl, sceneTooLarge } from "./storage.js";

export { CONTROLS };

/** How near (CSS px) a press must be to a key to grab it, with a mouse and with a finger. */
const REACH = { mouse: 12, touch: 22 };

const STYLE = `
  :host { display: block; position: relative; font: 14px system-ui, sans-serif;
    --bg: transparent; --fg: #1d2433; --curve: #2458d6; --key: #c93a24; --object: #0b7f57; --handle: #6b7280; color: var(--fg); }
  :host([theme=dark]) { --bg: #141821; --fg: #e6e9ef; --curve: #7ea2ff; --key: #ff7a63; --object: #3fd19a; --handle: #9aa3b2; }
  @media (prefers-color-scheme: dark) {
    :host(:not([theme=light]):not([theme=dark])) { --bg: #141821; --fg: #e6e9ef; --curve: #7ea2ff; --key: #ff7a63; --object: #3fd19a; --handle: #9aa3b2; }
  }
  :host([theme=light]) { --bg: #ffffff; }
  /* Fluid (the default): the stage is 8:5 of the width, the texts above it and the bar below
     add to the height. Filling a box the page sizes (fill, or a height): the stage takes what
     the rest leaves. */
  .wrap { display: flex; flex-direction: column; background: var(--bg); }
  .stage { position: relative; aspect-ratio: 8 / 5; min-height: 120px; }
  :host([fill]) .wrap, :host([height]) .wrap { position: absolute; inset: 0; }
  :host([fill]) .stage, :host([height]) .stage { aspect-ratio: auto; flex: 1; min-height: 0; }
  :host([fill]) .step, :host([height]) .step, :host([fill]) .task, :host([height]) .task, :host([fill]) .error, :host([height]) .error { max-height: 40%; overflow: auto; }
  canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
  :host([editable]) canvas { cursor: grab; touch-action: none; }
  .bar { display: flex; gap: 0.5rem; align-items: center; padding: 0.3rem; }
  .bar[hidden], [hidden] { display: none; }
  input[type=range] { flex: 1; }
  .step { margin: 0; padding: 0.4rem 0.5rem; line-height: 1.35; }
  .step b { display: block; }
  .error { color: #c93a24; padding: 0.5rem; white-space: pre-line; }
  .task { padding: 0.4rem 0.5rem; line-height: 1.35; }
  .task p, .task ul { margin: 0.2rem 0; }
  .task ul { padding-left: 1.2rem; }
  .task li.pass::marker { content: "✓ "; color: #0b7f57; }
  .task li.fail::marker { content: "✗ "; color: #c93a24; }
  .task .verdict { font-weight: 600; }
`;

export class InbetweenPlayer extends HTMLElement {
  static observedAttributes = ATTRIBUTES;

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
        el("p", { class: "step", part: "step", hidden: "" }, el("b"), el("span")),
        el("section", { class: "task", part: "task", hidden: "", "aria-live": "polite" },
          el("b", { class: "task-title" }), el("p", { class: "task-text" }), el("ul"),
          el("p", { class: "verdict" }, el("span"), " ", el("a", { class: "attempt", target: "_blank", rel: "noopener" }, "Link to this attempt"))),
        el("div", { class: "stage" }, el("canvas", { part: "stage" })),
        el("div", { class: "bar", part: "controls" },
          el("button", { type: "button", "data-control": "play" }, "Pause"),
          el("input", { type: "range", "data-control": "scrub", min: "0", max: "1", step: "0.001", "aria-label": "time" }),
          el("select", { "data-control": "kind", "aria-label": "kind" }),
          el("select", { "data-control": "speed", "aria-label": "speed" }, ...["keyed", "constant"].map((v) => el("option", { value: v }, `${v} speed`))),
          el("button", { type: "button", class: "reset", hidden: "" }, "Reset")),
        el("p", { class: "error", hidden: "" })),
    );
    this.$ = (sel) => root.querySelector(sel);
    for (const k of KIND_NAMES) {
      const o = document.createElement("option");
      o.value = o.textContent = k;
      this.$("[data-control=kind]").append(o);
    }
    this.playing = true;
    this.time = 0;
    this.options = readOptions((name) => this.getAttribute(name));
    this.$("[data-control=play]").addEventListener("click", () => (this.playing ? this.pause() : this.play()));
    const scrub = this.$("[data-control=scrub]");
    scrub.addEventListener("input", (e) => {
      this.pause();
      this.seek(Number(e.target.value) * (this.scene?.duration ?? 1));
    });
    // While the thumb is held it follows the pointer, not the time (keys move it from the time).
    scrub.addEventListener("pointerdown", () => (this.scrubbing = true));
    for (const end of ["pointerup", "pointercancel"]) scrub.addEventListener(end, () => (this.scrubbing = false));
    // The menus edit the person's scene; one the core refuses says why and shows what is in force.
    const menu = (name, f) => this.$(`[data-control=${name}]`).addEventListener("change", (e) => {
      try {
        this.edit(f(e.target.value));
      } catch (err) {
        this.fail("scene", `${name} ${e.target.value}: ${err.message}`);
      }
      e.target.value = this.scene?.[name] ?? (name === "speed" ? "keyed" : "");
    });
    menu("kind", (kind) => withKind(this.own, kind, this.core));
    menu("speed", (speed) => ({ ...this.own, speed }));
    this.$(".reset").addEventListener("click", () => this.original && this.edit(this.original));
    const canvas = this.$("canvas");
    canvas.addEventListener("pointerdown", (e) => this.press(e));
    canvas.addEventListener("pointermove", (e) => this.dragTo(e));
    canvas.addEventListener("pointerup", () => this.drop());
    canvas.addEventListener("pointercancel", () => this.drop(true));
    // Escape, wherever the focus is, calls a drag off: the key goes back.
    this.escape = (e) => e.key === "Escape" && this.drop(true);
    /** The messages shown inside the player, by source: an attribute, scene, start. */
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
    // A player scrolled out of sight keeps its time but does not draw.
    if (typeof IntersectionObserver === "function" && !this.seen) {
      this.visible = true;
      this.seen = new IntersectionObserver((entries) => (this.visible = entries.at(-1).isIntersecting));
      this.seen.observe(this);
    }
    // The overlays read `scene`, `curve`, `animation`, `time` and `core` of the player.
    this.overlays ??= new Overlays(this);
    this.applyOptions("connect");
    if (!this.scene && this.options.step === null && this.getAttribute("scene")) await this.loadUrl(this.getAttribute("scene"));
    else if (!this.scene && this.options.step === null && !this.requests) this.fail("scene", "scene: none given (a scene attribute, a tour-step, or load(doc))");
    if (this.frameLoop) return; // moved in the document: one loop is enough
    this.frameLoop = true;
    let last = performance.now();
    const frame = (now) => {
      if (!this.isConnected) {
        this.frameLoop = false;
        return;
      }
      if (this.playing && this.scene) this.seek(this.time + (now - last) / 1000);
      last = now;
      if (this.visible !== false || !this.state) this.draw();
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  attributeChangedCallback(name, old, value) {
    if (!this.core || old === value) return;
    if (name === "scene" && value) return this.loadUrl(value);
    this.applyOptions(name);
  }

  /**
   * Read the attributes again and apply them. `changed` names the attribute that changed
   * (or is "connect"): the state a person changes while watching (playing or paused, the
   * time, the scene) is set only by the attribute that says so, when it changes.
   */
  applyOptions(changed = null) {
    const o = (this.options = readOptions((name) => this.getAttribute(name)));
    for (const [name, message] of Object.entries(o.errors)) this.fail(name, message);
    for (const el of this.shadowRoot.querySelectorAll("[data-control]")) {
      el.hidden = !o.controls.includes(el.dataset.control) || (el.dataset.control === "scrub" && o.hide.includes("timeline"));
    }
    this.$(".reset").hidden = !o.editable;
    this.showBar();
    // Only what the attributes set, and only while they do: an author's own style stays.
    for (const [name, value] of [["width", o.width], ["height", o.height]]) {
      if (value !== null) this.style[name] = `${value}px`;
      else if (this.sized?.[name]) this.style[name] = "";
      (this.sized ??= {})[name] = value !== null;
    }
    const step = o.step === null ? null : STEPS[o.step - 1];
    this.$(".step").hidden = !step;
    if (step) {
      this.$(".step b").textContent = `${o.step}. ${step.title}`;
      this.$(".step span").textContent = step.text;
    }
    if (this.overlays) {
      const on = step && !this.hasAttribute("overlays") ? step.overlays : o.overlays;
      for (const name of Object.keys(this.overlays.show.on)) this.overlays.show.on[name] = on.includes(name);
      if (step?.ghost) this.overlays.show.ghost = step.ghost;
    }
    // No autoplay for a reader who asked for reduced motion; only `paused` changes it later.
    const reduced = typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches && !this.hasAttribute("autoplay");
    if (changed === "connect") this.playing = o.playing && !reduced; // no event: nothing has played yet
    if (changed === "paused") (o.playing ? this.play() : this.pause());
    if (step && (changed === "connect" || changed === "tour-step")) this.setScene(structuredClone(step.scene));
    if (!step && changed === "tour-step" && this.getAttribute("scene")) this.loadUrl(this.getAttribute("scene"));
    if (changed === "loop" && this.own) this.show(this.own);
    if (o.t !== null && (changed === "connect" || changed === "t")) this.seek(o.t);
  }

  /** Show (or, with null, clear) the error of `source` inside the player, as text. */
  fail(source, message) {
    this.errors[source] = message;
    const shown = Object.values(this.errors).filter(Boolean);
    const p = this.$(".error");
    p.textContent = shown.join("\n");
    p.hidden = !shown.length;
  }

  /** Play from the time shown: a `play` event when it was paused. */
  play() {
    if (this.playing) return;
    // A single run that has ended starts again.
    if (this.scene?.loop === "once" && this.time >= this.scene.duration) this.seek(0);
    this.playing = true;
    this.dispatchEvent(new Event("play"));
  }

  /** Pause: a `pause` event when it was playing. */
  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.dispatchEvent(new Event("pause"));
  }

  /** Go to time `t` (seconds, ≥ 0): a `timeupdate` event when the time changes. A scene that
   *  plays once stops at its end. */
  seek(t) {
    if (!(t >= 0 && t <= 1e9)) return; // as the t attribute: seconds in [0, 1e9]
    const end = this.scene?.loop === "once" ? this.scene.duration : Infinity;
    const time = Math.min(t, end);
    if (this.playing && time >= end) this.pause();
    if (time === this.time) return;
    this.time = time;
    this.dispatchEvent(new CustomEvent("timeupdate", { detail: { time } }));
  }

  /** Fetch a scene document and show it, unless a later request has been made meanwhile. */
  async loadUrl(url) {
    const request = ++this.requests;
    try {
      let res;
      try {
        res = await fetch(new URL(url, document.baseURI));
      } catch (e) {
        throw new Error(`scene: ${url} could not be fetched (${e.message})`);
      }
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
      if (this.options.t !== null) this.seek(this.options.t);
    } catch (e) {
      this.fail("scene", e.message);
    }
  }

  /** Show `scene` (with the `loop` attribute's mode over its own); throws (and keeps the one
   *  shown) when the core rejects it. What a person's edits start from, and Reset returns to. */
  setScene(scene) {
    this.show(scene);
    this.original = scene;
    this.fit();
  }

  /** Show the whole scene: the board, or, for keys beyond it, their box. */
  fit() {
    if (!this.view || !this.scene) return;
    const keys = this.scene.keys;
    if (keys.every(isOnBoard)) return this.view.reset();
    const xs = keys.map((k) => k.x), ys = keys.map((k) => k.y);
    this.view.fit([Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)]);
  }

  /** Show `scene`, the player's own edit of the one set: a `change` event with its document. */
  edit(scene, quiet = false) {
    this.show(scene);
    if (!quiet) this.dispatchEvent(new CustomEvent("change", { detail: { scene: toDocument(this.own) } }));
  }

  /** Show `scene`, the person's own (`own`), as `scene` with the `loop` attribute's mode. */
  show(scene) {
    const loop = this.options.loop;
    const shown = loop && scene.loop !== loop ? { ...scene, loop } : scene;
    const { animation, curve } = buildScene(this.core, shown);
    this.animation?.free();
    this.curve?.free();
    Object.assign(this, { own: scene, scene: shown, animation, curve });
    this.$("[data-control=kind]").value = shown.kind;
    this.$("[data-control=speed]").value = shown.speed ?? "keyed";
    this.fail("scene", null);
    this.showBar();
    this.checkTask();
  }

  /** The bar, unless there is no scene or no control in it to show. */
  showBar() {
    this.$(".bar").hidden = !this.scene || [...this.$(".bar").children].every((c) => c.hidden);
  }

  /** The scene's task, if it has one, checked by the core: each condition with what was
   *  measured, the verdict, and a link that carries this attempt (embed.html, editable). */
  checkTask() {
    const section = this.$(".task");
    const task = this.scene?.task;
    section.hidden = !task;
    this.taskResult = null;
    if (!task) return this.fail("task", null);
    let result;
    try {
      result = checkScene(this.core, this.own);
    } catch (e) {
      section.hidden = true;
      return this.fail("task", e.message);
    }
    this.fail("task", null);
    this.taskResult = result;
    this.$(".task-title").textContent = task.title ?? "Task";
    this.$(".task-text").textContent = task.text ?? "";
    this.$(".task-text").hidden = !task.text;
    const items = task.conditions.map((c, i) => {
      const li = document.createElement("li");
      const r = result.results[i];
      li.className = r.pass ? "pass" : "fail";
      li.textContent = `${describe(c)}: ${measured(c, r)}`;
      return li;
    });
    this.$(".task ul").replaceChildren(...items);
    const passed = result.results.filter((r) => r.pass).length;
    this.$(".verdict span").textContent = result.pass ? "Solved." : `${passed} of ${items.length} hold.`;
    // The attempt in embed.html (beside js/, or where the `embed` attribute says), with the
    // controls it was made with; none for a scene too large for a link.
    const link = this.$(".attempt");
    link.hidden = sceneTooLarge(this.own);
    // Only an http(s) page: never a javascript: or data: link. (Not a query parameter of
    // embed.html either, so that a link cannot send attempts elsewhere.)
    let base = new URL("../embed.html", import.meta.url);
    try {
      const given = this.getAttribute("embed") && new URL(this.getAttribute("embed"), document.baseURI);
      if (given && /^https?:$/.test(given.protocol)) base = given;
    } catch {
      // not a URL: the default
    }
    base.search = `?editable&controls=${encodeURIComponent(this.options.controls.join(","))}`;
    if (!link.hidden) link.href = shareUrl(this.own, base.href);
  }

  /** With `editable`: a press on a key grabs it (the nearest within reach). */
  press(e) {
    if (!this.options.editable || !this.scene || !this.view || e.button !== 0) return;
    const reach = e.pointerType === "touch" ? REACH.touch : REACH.mouse;
    const r = this.$("canvas").getBoundingClientRect();
    const [sx, sy] = [e.clientX - r.left, e.clientY - r.top];
    let best = null;
    this.scene.keys.forEach((k, i) => {
      const [kx, ky] = this.view.toScreen(k.x, k.y);
      const d = Math.hypot(kx - sx, ky - sy);
      if (d <= reach && (!best || d < best.d)) best = { i, d };
    });
    if (!best) return;
    e.preventDefault();
    this.$("canvas").setPointerCapture?.(e.pointerId);
    // Held where it was grabbed: the key keeps its offset from the pointer.
    const k = this.scene.keys[best.i];
    const [wx, wy] = this.view.toWorld(sx, sy);
    this.dragging = { key: best.i, dx: k.x - wx, dy: k.y - wy, from: this.own, moved: false };
    window.addEventListener("keydown", this.escape);
  }

  /** A grabbed key follows the pointer, kept on the board. */
  dragTo(e) {
    if (!this.dragging) return;
    const r = this.$("canvas").getBoundingClientRect();
    const [x, y] = this.view.toWorld(e.clientX - r.left, e.clientY - r.top);
    const clamp = (v, hi) => Math.min(Math.max(v, 0), hi);
    try {
      const d = this.dragging;
      this.edit(moveKey(this.own, d.key, clamp(x + d.dx, WORLD.width), clamp(y + d.dy, WORLD.height)), true);
      d.moved = true;
    } catch (err) {
      this.fail("scene", err.message);
    }
  }

  /** A drag's end: one `change` for it; `cancel` puts the key back. */
  drop(cancel = false) {
    const d = this.dragging;
    this.dragging = null;
    window.removeEventListener("keydown", this.escape);
    if (!d?.moved) return;
    if (cancel) this.edit(d.from, true);
    else this.dispatchEvent(new CustomEvent("change", { detail: { scene: toDocument(this.own) } }));
  }

  draw() {
    const { view, scene } = this;
    if (!view || !scene) return;
    const css = getComputedStyle(this);
    const color = (name, fallback) => css.getPropertyValue(name).trim() || fallback;
    const colors = {
      curve: color("--curve", "#2458d6"), key: color("--key", "#c93a24"), select: "#d98a00",
      object: color("--object", "#0b7f57"), handle: color("--handle", "#6b7280"), fg: color("--fg", "#1d2433"), bg: color("--bg", "#fff"),
    };
    const hide = this.options.hide;
    // Each overlay on its own: one that cannot draw says why, and the rest still draw.
    const piece = (name, f) => {
      view.ctx.save();
      try {
        f();
        if (this.errors[name]) this.fail(name, null);
      } catch (e) {
        this.fail(name, `${name}: ${e.message}`);
      }
      view.ctx.restore();
    };
    view.resize();
    view.begin();
    this.overlays.draw(view.ctx, view, colors, "under", piece);
    if (!hide.includes("handles")) drawHandles(view.ctx, scene, view, colors);
    strokeCurve(view.ctx, this.curve, view, { style: colors.curve });
    this.overlays.draw(view.ctx, view, colors, "over", piece);
    if (!hide.includes("keys")) drawKeys(view.ctx, scene, view, -1, colors, { knobs: !hide.includes("knobs") });
    const { x, y } = drawObjectAt(view.ctx, this.animation, this.time, view, colors.object);
    this.state = { x, y, time: this.time };
    const scrub = this.$("[data-control=scrub]");
    if (!this.scrubbing) scrub.value = String(phase(scene, this.time) / scene.duration);
    this.$("[data-control=play]").textContent = this.playing ? "Pause" : "Play";
  }
}

if (!customElements.get("inbetween-player")) customElements.define("inbetween-player", InbetweenPlayer);
