// Scenes whose animation has tracks of its own open with them, and are saved back with
// them; the parts the playground cannot edit (per-point channels beside the scale, tracks of
// vectors) are refused by name, never opened without them.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";
import { fromDocument, toDocument, animationSpec, DEFAULT_SCENE } from "../../www/js/scene.js";

const validate = (spec) => new core.Animation(spec).free();
const doc = (animation) => ({ ...toDocument(structuredClone(DEFAULT_SCENE)), animation });

test("a document with tracks opens with them and is written back with them", () => {
  const base = toDocument(structuredClone(DEFAULT_SCENE)).animation;
  const { speed, ease, keyTimes, ...timed } = base;
  void speed, void ease, void keyTimes;
  const track = { keys: [{ time: 0, value: 0 }, { time: base.duration, value: 1, handles: "tcb", tension: 0.5, continuity: 0, bias: 0 }] };
  for (const [animation, name] of [
    [{ ...timed, timing: track }, "timing"],
    [{ ...base, rotations: track }, "rotation"],
    [{ ...base, channels: { scale: track } }, "scale"],
    [{ ...base, channels: { ...base.channels, opacity: track } }, "opacity"],
  ]) {
    const scene = fromDocument(doc(animation), validate);
    assert.deepEqual(scene.tracks, { [name]: track }, name);
    assert.deepEqual(animationSpec(scene), animation, name); // nothing lost, nothing added
  }
  // The plain scene still opens, without tracks.
  assert.equal(fromDocument(doc(base), validate).tracks, null);
});

test("a document with parts the playground cannot edit is refused, naming the part", () => {
  const base = toDocument(structuredClone(DEFAULT_SCENE)).animation;
  const vector = { keys: [{ time: 0, value: [0, 1] }, { time: base.duration, value: [1, 0] }] };
  const perPoint = base.channels.scale.map(() => 0.5);
  for (const [animation, message] of [
    [{ ...base, channels: { ...base.channels, opacity: perPoint } }, /^Error: animation\.channels\.opacity: the playground keeps channels other than the scale as tracks/],
    [{ ...base, channels: { ...base.channels, color: vector } }, /^Error: animation\.channels\.color: the playground edits tracks of numbers/],
    [{ ...base, channels: { ...base.channels, timing: { keys: [{ time: 0, value: 1 }] } } }, /^Error: animation\.channels\.timing: the playground names its own timing so/],
  ]) {
    validate(animation); // the library plays it
    assert.throws(() => fromDocument(doc(animation), validate), message);
  }
});

test("in the page, the tracks look exactly like the per-key channels they replace", async () => {
  const { open, page } = await import("./browser.mjs");
  const env = await open();
  try {
    /** The stage's pixels at `times`, after `setup` ran on a paused page. */
    const frames = async (perKey, scene) => {
      const p = await page(env, "");
      const drawn = await p.evaluate(async ([perKey, scene]) => {
        const { store } = window.inbetween;
        if (perKey) {
          // The core refuses to make tracks: buildScene keeps the channels per key.
          store.core.Animation.prototype.toTracks = () => {
            throw new Error("animation: per key, for the comparison");
          };
        }
        store.playing = false;
        store.commit({ ...store.scene, ...scene });
        const out = [];
        for (const t of [0, 0.37, 1.3, 2.9, 4.4, 5.99]) {
          store.time = t;
          const f0 = window.inbetween.frames;
          await new Promise((done) => {
            const tick = () => (window.inbetween.frames > f0 + 1 ? done() : requestAnimationFrame(tick));
            requestAnimationFrame(tick);
          });
          const { object } = window.inbetween;
          out.push({ object, pixels: window.inbetween.view.canvas.toDataURL() });
        }
        return out;
      }, [perKey, scene]);
      assert.deepEqual(p.errors, []);
      await p.context().close();
      return drawn;
    };
    for (const scene of [{}, { speed: "constant", ease: "sine-in-out" }, { speed: "keyed", ease: "back-in-out", closed: false }]) {
      const [tracks, perKey] = [await frames(false, scene), await frames(true, scene)];
      tracks.forEach((f, i) => {
        const g = perKey[i];
        const turn = 2 * Math.PI;
        const da = f.object.angle - g.object.angle;
        assert.ok(Math.abs(f.object.x - g.object.x) < 1e-9 && Math.abs(f.object.y - g.object.y) < 1e-9, `${JSON.stringify(scene)}: the position at ${f.object.time}`);
        assert.ok(Math.abs(da - Math.round(da / turn) * turn) < 1e-5, `${JSON.stringify(scene)}: the angle at ${f.object.time}`);
        assert.ok(Math.abs(f.object.scale - g.object.scale) < 2e-6, `${JSON.stringify(scene)}: the scale at ${f.object.time}`);
        assert.equal(f.pixels, g.pixels, `${JSON.stringify(scene)}: the stage at ${f.object.time} s is drawn the same`);
      });
    }
  } finally {
    await env.close();
  }
});
