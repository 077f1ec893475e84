// The timeline: play and pause, the scrubber, and the key times as marks to drag. One tab
// stop: on the track, ←/→ scrub, [ and ] go to the previous/next key time (its mark becomes
// current), Shift+←/→ retime the current mark, Escape lets it go.
import { retime } from "./edits.js";
import { moveKeys, withTrack } from "./tracks.js";

/** The key times the marks show: the timing track's keys when the scene has one, else the
 *  animation's key times. */
function keyTimes(store) {
  const timing = store.scene.tracks?.timing;
  return timing ? timing.keys.map((k) => k.time) : store.animation.keyTimes;
}

/** The scene with mark `j` moved to `time`: a timing track's key, or a key time. */
function retimed(scene, j, time) {
  const timing = scene.tracks?.timing;
  if (!timing) return retime(scene, j, time);
  return withTrack(scene, "timing", moveKeys(timing, [j], time - timing.keys[j].time, 0));
}

/** The time within the cycle that the playhead shows for absolute time `t`. */
export function phase(scene, t) {
  const d = scene.duration;
  if (scene.loop === "once") return Math.min(Math.max(t, 0), d);
  if (scene.loop === "repeat") return ((t % d) + d) % d;
  const r = ((t % (2 * d)) + 2 * d) % (2 * d);
  return r < d ? r : 2 * d - r;
}

export class Timeline {
  constructor(store, els) {
    this.store = store;
    this.els = els; // { play, track, playhead, marks, readout }
    /** The mark elements, reused while the key times change (a drag keeps its element). */
    this.markEls = [];
    /** The mark the keyboard retimes, or -1. */
    this.current = -1;
    els.play.addEventListener("click", () => this.toggle());
    els.track.addEventListener("pointerdown", (e) => {
      if (e.button !== 0) return;
      const mark = e.target.closest(".mark");
      if (mark && !mark.disabled) return this.dragMark(e, Number(mark.dataset.index));
      this.scrubbing = true;
      els.track.setPointerCapture?.(e.pointerId);
      this.scrub(e);
    });
    els.track.addEventListener("pointermove", (e) => this.scrubbing && this.scrub(e));
    const stop = () => (this.scrubbing = false);
    els.track.addEventListener("pointerup", stop);
    els.track.addEventListener("pointercancel", stop);
    els.track.addEventListener("keydown", (e) => this.key(e));
  }

  toggle() {
    const { store } = this;
    // A single run that has ended starts again from the beginning.
    if (!store.playing && store.scene.loop === "once" && store.time >= store.scene.duration) store.time = 0;
    store.playing = !store.playing;
    this.render();
  }

  pause() {
    this.store.playing = false;
  }

  /** Time at a pointer event's x on the track. */
  timeAt(e) {
    const r = this.els.track.getBoundingClientRect();
    const f = Math.min(Math.max((e.clientX - r.left) / r.width, 0), 1);
    return f * this.store.scene.duration;
  }

  scrub(e) {
    this.pause();
    this.store.time = this.timeAt(e);
  }

  /** The last time the playhead can show: the end itself, except in a repeat, where the
   *  end is the next cycle's start. */
  end() {
    const d = this.store.scene.duration;
    return this.store.scene.loop === "repeat" ? d * (1 - 1e-9) : d;
  }

  /** Drag key time `j` with the pointer: one undoable edit for the gesture. */
  dragMark(e, j) {
    const { store } = this;
    const el = this.markEls[j];
    this.current = j;
    store.beginDrag();
    el.setPointerCapture?.(e.pointerId);
    const move = (ev) => store.drag(retimed(store.scene, j, this.timeAt(ev)));
    const up = () => {
      el.removeEventListener("pointermove", move);
      el.removeEventListener("pointerup", up);
      el.removeEventListener("pointercancel", up);
      store.endDrag();
    };
    el.addEventListener("pointermove", move);
    el.addEventListener("pointerup", up);
    el.addEventListener("pointercancel", up);
    e.preventDefault();
  }

  key(e) {
    const { store } = this;
    const d = store.scene.duration;
    const kt = keyTimes(store);
    const now = phase(store.scene, store.time);
    const arrow = { ArrowLeft: -1, ArrowRight: 1 }[e.key];
    if (arrow && e.shiftKey && this.current > 0 && this.current < kt.length - 1) {
      // The playhead stays on the key it retimes.
      if (store.commit(retimed(store.scene, this.current, kt[this.current] + arrow * d * 0.01))) {
        store.time = keyTimes(store)[this.current];
      }
    } else if (arrow) {
      this.pause();
      this.current = -1; // scrubbing leaves the key
      store.time = Math.min(Math.max(now + arrow * d * (e.shiftKey ? 0.1 : 0.01), 0), this.end());
    } else if (e.key === "Home" || e.key === "End") {
      this.pause();
      this.current = -1;
      store.time = e.key === "Home" ? 0 : this.end();
    } else if (e.key === "[" || e.key === "]") {
      // The previous or next key time from the playhead (a hair's width counts as on it).
      const eps = d * 1e-9;
      let j = -1;
      if (e.key === "]") j = kt.findIndex((t) => t > now + eps);
      else for (let i = kt.length - 1; i >= 0 && j < 0; i--) if (kt[i] < now - eps) j = i;
      if (j < 0) j = e.key === "]" ? kt.length - 1 : 0;
      this.pause();
      this.current = j;
      store.time = Math.min(kt[j], this.end());
    } else if (e.key === "Escape") {
      this.current = -1;
    } else return;
    e.preventDefault();
    this.render();
  }

  /** The key marks: one element per key time, moved (not rebuilt) as the times change. */
  marks() {
    const { store } = this;
    const kt = keyTimes(store);
    const d = store.scene.duration;
    const box = this.els.marks;
    while (this.markEls.length > kt.length) this.markEls.pop().remove();
    while (this.markEls.length < kt.length) {
      const b = document.createElement("button");
      b.type = "button";
      b.tabIndex = -1; // the track is the one tab stop; its keys reach every mark
      b.dataset.index = String(this.markEls.length);
      box.append(b);
      this.markEls.push(b);
    }
    if (this.current >= kt.length) this.current = -1;
    kt.forEach((t, j) => {
      const b = this.markEls[j];
      const fixed = j === 0 || j === kt.length - 1;
      const cls = `mark${fixed ? " fixed" : ""}${j === this.current ? " current" : ""}`;
      if (b.className !== cls) b.className = cls;
      const left = `${(100 * t) / d}%`;
      if (b.style.left !== left) b.style.left = left;
      // A timing key beyond the cycle (an imported one) has no place on it.
      b.hidden = !(t >= 0 && t <= d);
      b.disabled = fixed;
      const label = `key time ${j + 1}: ${t.toFixed(2)} s`;
      if (b.getAttribute("aria-label") !== label) b.setAttribute("aria-label", label);
      if (j === this.current) b.setAttribute("aria-current", "true");
      else b.removeAttribute("aria-current");
    });
  }

  render() {
    const { store, els } = this;
    this.marks();
    const d = store.scene.duration;
    const p = phase(store.scene, store.time);
    els.playhead.style.left = `${(100 * p) / d}%`;
    els.track.setAttribute("aria-valuenow", p.toFixed(2));
    els.track.setAttribute("aria-valuemax", String(d));
    const kt = keyTimes(store);
    const mark = this.current >= 0 ? `, key time ${this.current + 1} of ${kt.length} current` : "";
    els.track.setAttribute("aria-valuetext", `${p.toFixed(2)} s${mark}`);
    els.readout.textContent = `${p.toFixed(2)} / ${d.toFixed(2)} s`;
    els.play.textContent = store.playing ? "Pause" : "Play";
    els.play.setAttribute("aria-pressed", String(store.playing));
  }
}
