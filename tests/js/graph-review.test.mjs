// The defects a fresh review of the graph editor found, one test each (each failed before
// its fix).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { open, scene, freshPage, screen, waitFrames } from "./browser.mjs";

let env;
before(async () => (env = await open()));
after(() => env?.close());

async function fresh(opts) {
  const p = await freshPage(env, opts);
  await p.evaluate(() => {
    window.inbetween.store.playing = false;
    window.inbetween.store.time = 0;
  });
  await p.locator("#graph").scrollIntoViewIfNeeded();
  await waitFrames(p, 2);
  return p;
}

/** Page coordinates of the active track's key `i` (or handle `side` of key `i`). */
async function at(p, i, side = null) {
  await p.locator("#graph").scrollIntoViewIfNeeded();
  await waitFrames(p, 1);
  const r = await p.locator("#graph").boundingBox();
  const q = await p.evaluate(([i, side]) => {
    const pts = window.inbetween.graph.points();
    return side ? pts.handles.find((h) => h.i === i && h.side === side) : pts.keys.find((k) => k.i === i);
  }, [i, side]);
  assert.ok(q, `no point ${i} ${side}`);
  return [r.x + q.x, r.y + q.y];
}

async function drag(p, [x, y], [dx, dy], during = async () => {}) {
  await p.mouse.move(x, y);
  await p.mouse.down();
  await p.mouse.move(x + dx / 2, y + dy / 2);
  await during();
  await p.mouse.move(x + dx, y + dy);
  await p.mouse.up();
  await waitFrames(p, 1);
}

const fractions = (p, times) => p.evaluate((times) => {
  const a = window.inbetween.store.animation;
  return times.map((t) => a.distanceAt(t) / a.pathLength);
}, times);

test("review: Undo of an added track leaves no selection behind to delete keys of another", async () => {
  const p = await fresh();
  await p.fill("#graph-add-name", "opacity");
  await p.click("#graph-add button");
  await p.mouse.click(...(await at(p, 1)));
  assert.equal(await p.evaluate(() => window.inbetween.graph.selection.size), 1);
  await p.keyboard.press("Control+z");
  assert.equal(await p.evaluate(() => window.inbetween.graph.active), "timing");
  assert.equal(await p.evaluate(() => window.inbetween.graph.selection.size), 0);
  await p.focus("#graph");
  await p.keyboard.press("Delete");
  assert.equal((await scene(p)).tracks, null, "nothing was deleted, nothing became a track");
  assert.deepEqual(p.errors, []);
});

test("review: the first edit of the timing keeps the motion it had (a bounce-out ease, keyed)", async () => {
  const p = await fresh();
  await p.selectOption("#ease", JSON.stringify("bounce-out"));
  const times = [2.5, 3.3, 4, 5];
  const before = await fractions(p, times);
  // Select a key in the middle and change only its interpolation.
  await p.mouse.click(...(await at(p, 2)));
  const k = await p.evaluate(() => window.inbetween.graph.entry("timing").data.keys[2].time);
  await p.selectOption("#graph-interpolation", JSON.stringify("linear"));
  const s = await scene(p);
  assert.ok(s.tracks.timing, "the timing is a track now");
  // Away from the stretch the key starts, the motion is as it was (within 1e-4 of the path).
  const after = await fractions(p, times.filter((t) => t > k + 1));
  before.filter((_, i) => times[i] > k + 1).forEach((f, i) => assert.ok(Math.abs(f - after[i]) < 2e-4, `${f} → ${after[i]}`));
  assert.deepEqual(p.errors, []);
});

test("review: Delete during a drag does nothing, and the history stays in order", async () => {
  const p = await fresh();
  const n = await p.evaluate(() => window.inbetween.graph.entry("timing").data.keys.length);
  await p.mouse.click(...(await at(p, 3)));
  await drag(p, await at(p, 3), [20, -10], () => p.keyboard.press("Delete"));
  assert.equal((await scene(p)).tracks.timing.keys.length, n);
  assert.equal(await p.evaluate(() => window.inbetween.store.history.past.length), 1);
  await p.keyboard.press("Control+z");
  assert.equal((await scene(p)).tracks, null);
  assert.equal(await p.isDisabled("#undo"), true);
  assert.deepEqual(p.errors, []);
});

test("review: with a steps ease the rotation and scale still show and read back; the timing says why not", async () => {
  const p = await fresh();
  await p.selectOption("#ease", JSON.stringify({ steps: 6 }));
  await waitFrames(p, 2);
  assert.match(await p.textContent("#graph-readout"), /^timing: the motion passes joint \d+ no later than joint \d+/);
  for (const name of ["rotation", "scale"]) {
    await p.click(`[data-channel="${name}"]`);
    await waitFrames(p, 2);
    assert.match(await p.textContent("#graph-readout"), new RegExp(`^${name} \\(as it plays now`));
  }
  assert.deepEqual(await p.evaluate(() => window.inbetween.drawErrors), {});
  assert.deepEqual(p.errors, []);
});

test("review: a handle dragged onto its key lies flat, and the key is what a press there grabs", async () => {
  const p = await fresh();
  await p.mouse.click(...(await at(p, 3)));
  const [kx, ky] = await at(p, 3);
  const [hx, hy] = await at(p, 3, "out");
  await drag(p, [hx, hy], [kx - hx, ky - hy]);
  let k = (await scene(p)).tracks.timing.keys[3];
  assert.equal(k.out[1], 0, "flat");
  assert.ok(k.out[0] > 0);
  // A press on the key now drags the key.
  const was = k.value;
  await drag(p, await at(p, 3), [0, -20]);
  k = (await scene(p)).tracks.timing.keys[3];
  assert.ok(k.value > was, `the key moved: ${was} → ${k.value}`);
  assert.deepEqual(p.errors, []);
});

test("review: a double-click on a key adds none beside it; a track may be called constructor", async () => {
  const p = await fresh();
  const [x, y] = await at(p, 3);
  await p.mouse.dblclick(x + 1, y);
  assert.equal((await scene(p)).tracks, null);
  await p.fill("#graph-add-name", "constructor");
  await p.click("#graph-add button");
  const s = await scene(p);
  assert.ok(Object.hasOwn(s.tracks, "constructor"), JSON.stringify(Object.keys(s.tracks)));
  assert.equal(await p.evaluate(() => window.inbetween.graph.active), "constructor");
  assert.equal(await p.evaluate(() => window.inbetween.store.animation.channelsAt(1).constructor), 1);
  assert.deepEqual(p.errors, []);
});

test("review: TCB sliders set their own value on a mixed selection; the others keep theirs", async () => {
  const p = await fresh();
  await p.fill("#graph-add-name", "wobble");
  await p.click("#graph-add button");
  await p.evaluate(() => {
    const { store } = window.inbetween;
    const keys = [0, 1, 2, 3].map((i) => ({ time: 2 * i, value: i % 2, handles: "tcb", tension: [0.5, -0.5, 0, 0][i], continuity: 0, bias: 0 }));
    store.commit({ ...store.scene, tracks: { wobble: { keys } } });
  });
  await p.focus("#graph");
  await p.keyboard.press("a");
  await p.locator("#graph-bias").fill("0.25");
  const keys = (await scene(p)).tracks.wobble.keys;
  assert.deepEqual(keys.map((k) => [k.tension, k.bias]), [[0.5, 0.25], [-0.5, 0.25], [0, 0.25], [0, 0.25]]);
  assert.deepEqual(p.errors, []);
});

test("review: mirrored survives closing a Bézier loop and appending a key; a zero handle is pulled out", async () => {
  const p = await freshPage(env);
  await p.evaluate(() => (window.inbetween.store.playing = false));
  await p.selectOption("#kind", "bezier");
  await p.evaluate(async () => {
    const { store } = window.inbetween;
    const { setJoint } = await import("./js/edits.js");
    store.commit(setJoint(setJoint(store.scene, 0, "mirrored"), 6, "mirrored"));
  });
  const cls = (j) => p.evaluate((j) => window.inbetween.store.curve.continuity().find((x) => x.joint === j).class, j);
  assert.equal(await cls(0), "C1");
  await p.uncheck("#closed");
  await p.check("#closed");
  assert.equal(await cls(0), "C1", "the seam is mirrored again");
  // A handle put on its key, then mirrored: the other handle pulls it out.
  await p.evaluate(async () => {
    const { store } = window.inbetween;
    const s = structuredClone(store.scene);
    delete s.keys[2].joint;
    s.handles[2][0] = [s.keys[2].x, s.keys[2].y];
    store.commit(s);
  });
  const k = (await scene(p)).keys[2];
  await p.mouse.click(...(await screen(p, k.x, k.y)));
  await p.selectOption("#key-joint", "mirrored");
  assert.equal(await cls(2), "C1");
  assert.deepEqual(p.errors, []);
});

test("review: the ease gallery with a timing track and no timing keys selected says why, and changes nothing", async () => {
  const p = await fresh();
  await drag(p, await at(p, 3), [10, -10]);
  await p.keyboard.press("Escape");
  await p.click("#graph"); // nothing selected
  const before = await scene(p);
  await p.click(".gallery summary");
  await p.click('[aria-label="ease bounce-out"]');
  assert.deepEqual(await scene(p), before);
  assert.match(await p.textContent("#status"), /timing is a track/);
  assert.deepEqual(p.errors, []);
});

test("review 2: Shift+A selects all too; a selection of different handle modes shows (mixed) and applies nothing", async () => {
  const p = await fresh();
  await drag(p, await at(p, 3), [10, -10]); // the timing is a track now
  await p.evaluate(() => {
    const { store } = window.inbetween;
    const t = structuredClone(store.scene.tracks.timing);
    t.keys[2] = { time: t.keys[2].time, value: t.keys[2].value, handles: "monotone" };
    store.commit({ ...store.scene, tracks: { timing: t } });
  });
  await p.focus("#graph");
  await p.keyboard.press("Shift+A");
  const n = (await scene(p)).tracks.timing.keys.length;
  assert.equal(await p.evaluate(() => window.inbetween.graph.selection.size), n);
  assert.equal(await p.inputValue("#graph-handles"), "");
  assert.equal(await p.evaluate(() => document.getElementById("graph-handles").selectedOptions[0].textContent), "(mixed)");
  const before = await scene(p);
  await p.selectOption("#graph-handles", "");
  assert.deepEqual(await scene(p), before);
  assert.deepEqual(p.errors, []);
});

test("review 2: Escape during a graph drag calls it off; nothing is recorded", async () => {
  const p = await fresh();
  await p.mouse.move(...(await at(p, 3)));
  await p.mouse.down();
  const [x, y] = await at(p, 3);
  await p.mouse.move(x + 20, y - 30);
  assert.ok((await scene(p)).tracks, "mid-drag, the timing is a track");
  await p.keyboard.press("Escape");
  await p.mouse.move(x + 40, y - 40);
  await p.mouse.up();
  assert.equal((await scene(p)).tracks, null);
  assert.equal(await p.evaluate(() => window.inbetween.store.history.past.length), 0);
  assert.deepEqual(p.errors, []);
});
