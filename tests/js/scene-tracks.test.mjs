// Scenes whose animation has parts the playground cannot edit yet (tracks of their own,
// channels beside the scale) are refused by name when opened, never opened without them.
import { test } from "node:test";
import assert from "node:assert/strict";
import core from "./core.mjs";
import { fromDocument, toDocument, DEFAULT_SCENE } from "../../www/js/scene.js";

const validate = (spec) => new core.Animation(spec).free();
const doc = (animation) => ({ ...toDocument(structuredClone(DEFAULT_SCENE)), animation });

test("a document with tracks or other channels is refused, naming the part", () => {
  const base = toDocument(structuredClone(DEFAULT_SCENE)).animation;
  const { speed, ease, keyTimes, ...timed } = base;
  void speed, void ease, void keyTimes;
  const track = { keys: [{ time: 0, value: 0 }, { time: base.duration, value: 1 }] };
  for (const [animation, message] of [
    [{ ...timed, timing: track }, /^Error: animation\.timing: the playground does not edit tracks yet/],
    [{ ...base, rotations: track }, /^Error: animation\.rotations: the playground does not edit tracks yet/],
    [{ ...base, channels: { scale: track } }, /^Error: animation\.channels\.scale: the playground does not edit tracks yet/],
    [{ ...base, channels: { ...base.channels, opacity: track } }, /^Error: animation\.channels\.opacity: the playground edits the scale channel only/],
  ]) {
    validate(animation); // the library plays it
    assert.throws(() => fromDocument(doc(animation), validate), message);
  }
  // The plain scene still opens.
  assert.equal(fromDocument(doc(base), validate).keys.length, DEFAULT_SCENE.keys.length);
});
