// Animation.toGltf, loaded by three.js's GLTFLoader in Node and played by its AnimationMixer,
// against Animation.positionAt.
import { test } from "node:test";
import assert from "node:assert/strict";
import { AnimationMixer } from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import core from "./core.mjs";

// three's FileLoader reports progress with the browser's ProgressEvent, which Node lacks.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, { lengthComputable: false, loaded: 0, total: 0, ...init });
  }
};

const PATH = { kind: "catmull-rom", points: [[0, 0], [100, 60], [220, 40], [300, 160], [180, 260]] };

function load(json) {
  return new Promise((resolve, reject) => new GLTFLoader().parse(json, "", resolve, reject));
}

/** The largest distance, over one cycle, between three's playback and positionAt. */
async function worst(spec) {
  const a = new core.Animation(spec);
  const gltf = await load(a.toGltf());
  const node = gltf.scene.getObjectByName("object");
  const mixer = new AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  let max = 0;
  const n = 400;
  for (let k = 0; k <= n; k++) {
    const t = (a.duration * k) / n * (1 - 1e-9);
    mixer.setTime(t);
    const p = a.positionAt(t);
    max = Math.max(max, Math.hypot(node.position.x - p[0], node.position.y - p[1], node.position.z - (p[2] ?? 0)));
  }
  const size = Math.hypot(300, 260);
  return { rel: max / size, interpolation: JSON.parse(a.toGltf()).animations[0].samplers[0].interpolation, gltf };
}

test("keyed timing exports exactly (CUBICSPLINE), within 1e-6 of the size", async () => {
  const r = await worst({ path: PATH, duration: 4, keyTimes: [0, 0.5, 2, 3, 4] });
  assert.equal(r.interpolation, "CUBICSPLINE");
  assert.ok(r.rel <= 1e-6, `relative error ${r.rel}`);
});

test("constant speed and eases export sampled (LINEAR), within the stated 1e-4 of the size", async () => {
  for (const extra of [{ speed: "constant" }, { ease: "sine" }, { ease: "bounce-out", speed: "constant" }]) {
    const r = await worst({ path: PATH, duration: 3, ...extra });
    assert.equal(r.interpolation, "LINEAR");
    assert.ok(r.rel <= 1e-4, `${JSON.stringify(extra)}: relative error ${r.rel}`);
  }
});

test("a turning object gets a rotation channel of unit quaternions", async () => {
  const a = new core.Animation({ path: PATH, duration: 2, orient: "path" });
  const doc = JSON.parse(a.toGltf());
  assert.deepEqual(doc.animations[0].channels.map((c) => c.target.path), ["translation", "rotation"]);
  const gltf = await load(a.toGltf());
  const node = gltf.scene.getObjectByName("object");
  const mixer = new AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  mixer.setTime(0.7);
  const s = a.stateAt(0.7);
  const angle = 2 * Math.atan2(node.quaternion.z, node.quaternion.w);
  const d = Math.atan2(Math.sin(angle - s[2]), Math.cos(angle - s[2]));
  assert.ok(Math.abs(d) < 0.02, `heading ${angle} vs ${s[2]}`);
  assert.equal(doc.asset.version, "2.0");
});

test("a scale track is the node's scale: STEP, LINEAR and CUBICSPLINE exact, anything else sampled within 1e-4 of its range", async () => {
  const K = (time, value, x = {}) => ({ time, value, ...x });
  const keys = [K(0, 1), K(1, 2), K(2.5, 0.5), K(4, 1.5)];
  for (const [track, interpolation, tol] of [
    [{ keys, interpolation: "hold" }, "STEP", 1e-7],
    [{ keys, interpolation: "linear" }, "LINEAR", 1e-6],
    [{ keys }, "CUBICSPLINE", 1e-6], // auto-clamped: found handles, a third of each stretch
    [{ keys, handles: "monotone" }, "CUBICSPLINE", 1e-6],
    [{ keys, interpolation: "sine-in-out" }, "LINEAR", 1e-4 * 1.5],
    [{ keys: [K(0.5, 1), K(3, 2)], after: "mirror" }, "LINEAR", 1e-4 * 1.0],
  ]) {
    const a = new core.Animation({ path: PATH, duration: 4, channels: { scale: track } });
    const doc = JSON.parse(a.toGltf());
    const channel = doc.animations[0].channels.find((c) => c.target.path === "scale");
    assert.ok(channel, "a scale channel");
    assert.equal(doc.animations[0].samplers[channel.sampler].interpolation, interpolation, JSON.stringify(track));
    const gltf = await load(a.toGltf());
    const node = gltf.scene.getObjectByName("object");
    const mixer = new AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]).play();
    let max = 0;
    for (let k = 0; k <= 200; k++) {
      const t = (4 * k) / 200 * (1 - 1e-9);
      // A hold's jump falls between two samples of a step: compare just after each key.
      if (interpolation === "STEP" && keys.some((x) => Math.abs(x.time - t) < 1e-6)) continue;
      mixer.setTime(t);
      const want = a.channelsAt(t).scale;
      max = Math.max(max, Math.abs(node.scale.x - want), Math.abs(node.scale.z - want));
    }
    assert.ok(max <= tol, `${JSON.stringify(track)}: off by ${max}`);
    a.free();
  }
  // Channels glTF cannot target are left out.
  const b = new core.Animation({ path: PATH, duration: 4, channels: { opacity: { keys } } });
  assert.deepEqual(JSON.parse(b.toGltf()).animations[0].channels.map((c) => c.target.path), ["translation"]);
  b.free();
});
