// The timeline: play and pause, the scrubber, and the key times as marks to drag.
import { retime } from "./edits.js";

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
    this.marksFor = "";
    els.play.addEventListener("click", () => this.toggle());
    els.track.addEventListener("pointerdown", (e) => {
      if (e.target.closest(".mark")) return;
      this.scrubbing = true;
      els.track.setPointerCapture?.(e.pointerId);
      this.scrub(e);
    });
    els.track.addEventListener("pointermove", (e) => this.scrubbing && this.scrub(e));
    const stop = () => (this.scrubbing = false);
    els.track.addEventListener("pointerup", stop);
    els.track.addEventListener("pointercancel", stop);
    els.track.addEventListener("keydown", (e) => {
      const step = { ArrowLeft: -1, ArrowRight: 1 }[e.key];
      if (!step || e.target.closest(".mark")) return;
      this.pause();
      const d = this.store.scene.duration;
      this.store.time = Math.min(Math.max(phase(this.store.scene, this.store.time) + step * d * 0.01, 0), d);
      e.preventDefault();
    });
  }

  toggle() {
    this.store.playing = !this.store.playing;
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

  /** Rebuild the key marks when the key times change. */
  marks() {
    const { store } = this;
    const kt = store.animation.keyTimes;
    const sig = `${kt.join(",")}|${store.scene.duration}`;
    if (sig === this.marksFor) return;
    this.marksFor = sig;
    const d = store.scene.duration;
    const box = this.els.marks;
    box.replaceChildren();
    kt.forEach((t, j) => {
      const fixed = j === 0 || j === kt.length - 1;
      const b = document.createElement("button");
      b.type = "button";
      b.className = fixed ? "mark fixed" : "mark";
      b.style.left = `${(100 * t) / d}%`;
      b.setAttribute("aria-label", `key time ${j + 1}: ${t.toFixed(2)} s${fixed ? "" : " (arrows to retime)"}`);
      b.disabled = fixed;
      if (!fixed) {
        b.addEventListener("pointerdown", (e) => {
          store.beginDrag();
          b.setPointerCapture?.(e.pointerId);
          const move = (ev) => store.drag(retime(store.scene, j, this.timeAt(ev)));
          const up = () => {
            b.removeEventListener("pointermove", move);
            store.endDrag();
          };
          b.addEventListener("pointermove", move);
          b.addEventListener("pointerup", up, { once: true });
          e.stopPropagation();
        });
        b.addEventListener("keydown", (e) => {
          const step = { ArrowLeft: -1, ArrowRight: 1 }[e.key];
          if (!step) return;
          store.commit(retime(store.scene, j, kt[j] + step * d * 0.01));
          e.preventDefault();
        });
      }
      box.append(b);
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
    els.readout.textContent = `${p.toFixed(2)} / ${d.toFixed(2)} s`;
    els.play.textContent = store.playing ? "Pause" : "Play";
    els.play.setAttribute("aria-pressed", String(store.playing));
  }
}
