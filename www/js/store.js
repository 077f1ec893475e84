// The page's state in one place: the scene, the core objects built from it, the clock's
// time, the selection. Views read it each frame; edits go through `commit` or a drag.
import { buildScene, defaultScene } from "./scene.js";
import { History } from "./history.js";
import { canonicalText, sceneTooLarge } from "./storage.js";

export class Store {
  /** `autosave.save(text)` keeps each edit's canonical text; by default nothing is kept. */
  constructor(core, scene = defaultScene(), { autosave = { save() {} } } = {}) {
    this.core = core;
    this.autosave = autosave;
    this.history = new History();
    this.listeners = new Set();
    this.time = 0;
    this.playing = true;
    this.selected = -1;
    this.dragStart = null;
    this.built = null;
    /** Counts the changes: a message reported at the current count belongs to this change. */
    this.changes = 0;
    /** Milliseconds spent applying edits since the last frame: part of that frame's work. */
    this.pendingMs = 0;
    const built = this.build(scene);
    this.scene = scene;
    this.apply(built);
  }

  /** The core objects for `scene`; throws the core's Error when the scene is invalid. */
  build(scene) {
    return buildScene(this.core, scene);
  }

  apply({ animation, curve }) {
    if (this.built) {
      this.built.animation.free();
      this.built.curve.free();
    }
    this.built = { animation, curve };
    this.animation = animation;
    this.curve = curve;
    if (this.selected >= this.scene.keys.length) this.selected = this.scene.keys.length - 1;
  }

  /**
   * Replace the scene; false (and nothing changed) when the core rejects it or, for an edit
   * that is kept (`persist`), when its document would pass the size limit. The "change"
   * event says `how`: "edit" (recorded), "undo", "redo" or "drag" (a step of a gesture).
   */
  set(next, { record = true, persist = true, how = record ? "edit" : "drag" } = {}) {
    let built;
    const t0 = performance.now();
    let text = null;
    try {
      if (persist) {
        const big = sceneTooLarge(next);
        if (big) throw new Error(`That edit would make the scene ${big} as exported; it was not applied.`);
        text = canonicalText(next);
      }
      built = this.build(next);
    } catch (e) {
      this.pendingMs += performance.now() - t0;
      this.emit("error", e);
      return false;
    }
    if (record) this.history.record(this.scene);
    this.scene = next;
    this.changes++;
    this.apply(built);
    if (persist) this.autosave.save(text);
    this.emit("change", how); // the views' own updates count as this edit's work too
    this.pendingMs += performance.now() - t0;
    return true;
  }

  /** An edit the person made, undoable; none while a drag is in progress (a key pressed
   *  mid-gesture): the gesture's start would be recorded after it, out of order. */
  commit(next) {
    if (this.dragStart !== null) return false;
    return this.set(next);
  }

  /** A drag: one history entry for the whole gesture. */
  beginDrag() {
    this.dragStart = JSON.stringify(this.scene);
  }

  drag(next) {
    return this.set(next, { record: false, persist: false });
  }

  /** The end of a drag: one undoable edit, kept; undone when it passes the size limit. */
  endDrag() {
    const start = this.dragStart;
    this.dragStart = null;
    if (start === null || start === JSON.stringify(this.scene)) return;
    const big = sceneTooLarge(this.scene);
    if (big) {
      this.set(JSON.parse(start), { record: false, persist: false });
      this.emit("error", new Error(`That edit would make the scene ${big} as exported; it was not applied.`));
      return;
    }
    this.history.record(JSON.parse(start));
    this.changes++;
    this.autosave.save(canonicalText(this.scene));
    this.emit("change", "edit");
  }

  /** A drag called off (a second finger came down for a pinch): the scene as it was before
   *  it, nothing recorded, nothing saved. */
  cancelDrag() {
    const start = this.dragStart;
    if (start === null) return;
    this.dragStart = null;
    this.set(JSON.parse(start), { record: false, persist: false });
  }

  /** Undo and Redo wait for the end of a drag: the gesture is not in the history yet, and the
   *  pointer still holds a key, handle or mark of the scene on screen. */
  undo() {
    if (this.dragStart !== null) return;
    const prev = this.history.undo(this.scene);
    if (prev) this.set(prev, { record: false, how: "undo" });
  }

  redo() {
    if (this.dragStart !== null) return;
    const next = this.history.redo(this.scene);
    if (next) this.set(next, { record: false, how: "redo" });
  }

  on(event, f) {
    this.listeners.add([event, f]);
  }

  /** Tell the listeners; one that throws is reported as an error, and the rest still run. */
  emit(event, data) {
    for (const [e, f] of this.listeners) {
      if (e !== event) continue;
      try {
        f(data);
      } catch (err) {
        if (event === "error") console.error(err);
        else this.emit("error", err);
      }
    }
  }
}
