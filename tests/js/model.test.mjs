// Model-based test of the scene's life, against the rules of issue 14 (keeping work and
// staying in step). A seeded random walk drives the page through its real UI paths — keys
// nudged and deleted with the keyboard, dragged and added with the mouse, the panel's
// controls, #undo/#redo and Ctrl+Z/Ctrl+Shift+Z/Ctrl+Y, #reset, #share, files set on
// #import (valid, broken, over 256 KB, over 256 KB only as exported, just under the limit and
// then grown), reloads, `page.goto(url + "#scene=…")` (valid and broken links, on load and by
// hashchange), another tab in the same browser, localStorage.setItem made to throw
// QuotaExceededError for a while (an init-script switch), an unreadable saved entry, and
// #recover/#recover-dismiss. Cheap steps go through the page's own handlers in one
// page.evaluate (a dispatched keydown, a button's click(), a change event) 70 % of the time.
//
// The model holds what the person must see and what must be kept: the scene (its document,
// scene.js's `toDocument`, and where known the exact JSON of `store.scene`), the undo and
// redo stacks (history is not kept across loads; a link opened on load is one undoable edit
// over the saved scene), the autosaved entry, the recovery slot, whether storage is full.
// After every step: the page's scene is the model's, Undo/Redo are enabled exactly when the
// stacks hold something, `inbetween.scene` and `inbetween.recovery` hold what the model says
// and #recover is shown exactly when the slot is full, #save-state says "saved"/"not saved"
// as it should, the address never keeps `#scene=`, the frame counter moves on, no page error.
// Each kind of step adds its own checks (the key moved by the step, the message in #status,
// the size limit, storage untouched by broken links and files, the download of unreadable
// text, …).
//
// Defaults: MODEL_SEED=14, MODEL_STEPS=700: about 3 minutes on this 2-core machine, depending on
// what else runs. A long run:
//   MODEL_STEPS=20000 MODEL_SEED=$RANDOM node --test --test-concurrency=1 tests/js/model.test.mjs
// A failure prints the check, the seed, the step and the last 20 actions; the same seed and
// MODEL_STEPS replay it. For diagnosis only: MODEL_ACTIONS=nudge,undo,… runs only those
// actions (names in ACTIONS below; "edit" stands for every edit; -name leaves one out),
// MODEL_IGNORE=save-state,… skips checks by the name in brackets in their message,
// MODEL_BIG=near,… limits the large imports, MODEL_VERBOSE=1 logs every action.
import { mulberry32 } from "./random.mjs";
import { test, before, after } from "node:test";
import { isDeepStrictEqual } from "node:util";
import { writeFileSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { open, shot } from "./browser.mjs";

const SEED = Number(process.env.MODEL_SEED ?? 14) >>> 0;
const STEPS = Number(process.env.MODEL_STEPS ?? 700);
const NAMES = (process.env.MODEL_ACTIONS ?? "").split(",").filter(Boolean);
const ONLY = NAMES.some((n) => !n.startsWith("-")) ? new Set(NAMES) : null;
const NOT = new Set(NAMES.filter((n) => n.startsWith("-")).map((n) => n.slice(1)));
const IGNORE = new Set((process.env.MODEL_IGNORE ?? "").split(",").filter(Boolean));
const VERBOSE = !!process.env.MODEL_VERBOSE;

const LIMIT = 262144; // bytes of a scene document as exported (pretty-printed, UTF-8)
const KINDS = ["linear", "hermite", "bezier", "bspline", "catmull-rom", "natural"];
/** Real mouse clicks, without Playwright's wait for the element to stand still. */
const FORCE = { force: true };
const MOD = process.platform === "darwin" ? "Meta" : "Control";

let env;
let dir;
before(async () => {
  env = await open();
  dir = mkdtempSync(join(tmpdir(), "inbetween-model-"));
});
after(async () => {
  await env?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

// ---------------------------------------------------------------- randomness

const rng = mulberry32(SEED);
const int = (n) => Math.floor(rng() * n);
const pick = (a) => a[int(a.length)];
const chance = (p) => rng() < p;
const round = (v, d = 1) => Math.round(v * 10 ** d) / 10 ** d;

// ---------------------------------------------------------------- failures

class ModelFailure extends Error {}
const log = [];
let step = 0;
function act(text) {
  log.push(`${step}: ${text}`);
  if (log.length > 200) log.shift();
  if (VERBOSE) console.log(`${step}: ${text}`);
}
function fail(check, message) {
  if (IGNORE.has(check)) return;
  throw new ModelFailure(`[${check}] ${message}`);
}
const short = (v) => {
  const s = JSON.stringify(v);
  return s === undefined ? "undefined" : s.length > 160 ? `${s.slice(0, 157)}…` : s;
};
/** The first path where `a` and `b` differ, with both values. */
function diff(a, b, path = "") {
  if (isDeepStrictEqual(a, b)) return null;
  const obj = (v) => typeof v === "object" && v !== null;
  if (!obj(a) || !obj(b) || Array.isArray(a) !== Array.isArray(b)) return `${path || "(root)"}: page ${short(a)}, model ${short(b)}`;
  for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
    const d = diff(a[k], b[k], path + (Array.isArray(a) ? `[${k}]` : `.${k}`));
    if (d) return d;
  }
  return `${path}: differ`;
}

// ---------------------------------------------------------------- the page

/** An init script: a switch that makes localStorage.setItem throw QuotaExceededError. */
function quotaSwitch() {
  const proto = Storage.prototype;
  if (proto.__modelWrapped) return;
  const set = proto.setItem;
  const get = proto.getItem;
  proto.__modelWrapped = true;
  window.__modelSetItem = (k, v) => set.call(localStorage, k, v);
  proto.setItem = function (k, v) {
    if (this === window.localStorage && get.call(this, "model.full") === "1") {
      throw new DOMException("The quota has been exceeded.", "QuotaExceededError");
    }
    return set.call(this, k, v);
  };
  // A flag set whenever #status is written (even with the same text), for the waits.
  document.addEventListener("DOMContentLoaded", () => {
    window.__statusTouched = false;
    const s = document.getElementById("status");
    if (s) new MutationObserver(() => (window.__statusTouched = true)).observe(s, { childList: true, characterData: true, subtree: true });
  });
  /** One action through the page's own handlers (a keydown, a click(), a change), for the
   *  cheap share of the steps: the same handlers the real events reach. */
  window.__modelAct = ({ select, key, target = "#stage", ctrl = false, shift = false, click, change, value }) => {
    if (select !== undefined) window.inbetween.store.selected = select;
    if (key) {
      const el = document.querySelector(target);
      el.focus();
      const init = { key, bubbles: true, cancelable: true, ctrlKey: ctrl, shiftKey: shift };
      el.dispatchEvent(new KeyboardEvent("keydown", init));
      el.dispatchEvent(new KeyboardEvent("keyup", init));
    }
    if (click) document.querySelector(click).click();
    if (change) {
      const el = document.querySelector(change);
      el.value = value;
      el.dispatchEvent(new Event("input", { bubbles: true }));
      el.dispatchEvent(new Event("change", { bubbles: true }));
    }
  };
}

async function newTab(context, url) {
  const p = await context.newPage();
  p.setDefaultTimeout(5000);
  p.errors = [];
  p.on("pageerror", (e) => p.errors.push(String(e)));
  await p.goto(url);
  await ready(p);
  return p;
}

/** After a load: the first frames drawn. */
async function ready(p) {
  await p.waitForFunction(() => window.inbetween?.frames > 2, null, { timeout: 10000 });
  p.lastFrames = -1;
  p.lastFrameAt = 0;
}

/** Everything the checks look at, in one call, after the in-page action `act` if given. */
const observe = async (p, act = null) => {
  const obs = await p.evaluate(async (act) => {
    if (act) window.__modelAct(act);
    const app = window.inbetween;
    const { toDocument } = await import(new URL("js/scene.js", document.baseURI).href);
    const s = app.store.scene;
    const doc = toDocument(s);
    const $ = (id) => document.getElementById(id);
    const ls = (k) => localStorage.getItem(k);
    return {
      raw: JSON.stringify(s),
      docText: JSON.stringify(doc),
      size: new TextEncoder().encode(JSON.stringify(doc, null, 2)).length,
      undoDisabled: $("undo").disabled,
      redoDisabled: $("redo").disabled,
      saved: ls("inbetween.scene"),
      recovery: ls("inbetween.recovery"),
      recover: $("recover") ? !$("recover").hidden : null,
      saveState: $("save-state") ? $("save-state").textContent.trim() : null,
      status: $("status").textContent,
      statusError: $("status").classList.contains("error"),
      closedBox: $("closed").checked,
      duration: $("duration").value,
      hash: location.hash,
      href: location.href,
      shareUrl: $("share-url").value,
      frames: app.frames,
      now: performance.now(),
      scale: app.view.scale,
    };
  }, act);
  // Texts cross faster than objects; parsed here.
  obs.scene = JSON.parse(obs.raw);
  obs.doc = JSON.parse(obs.docText);
  return obs;
};

/** Scroll the stage into view (a long title can push it down); its geometry and everything
 *  on it that a pointer can pick. */
const stageInfo = (p) =>
  p.evaluate(() => {
    document.getElementById("stage").scrollIntoView({ block: "start" });
    const { store, view } = window.inbetween;
    const r = view.canvas.getBoundingClientRect();
    const s = store.scene;
    const sc = (x, y) => [r.left + view.offset.x + x * view.scale, r.top + view.offset.y + y * view.scale];
    const keys = s.keys.map((k) => sc(k.x, k.y));
    const others = [];
    for (const k of s.keys) {
      const d = 26 / view.scale; // the rotation knob, 26 px along the key's angle
      others.push(sc(k.x + d * Math.cos(k.angle), k.y + d * Math.sin(k.angle)));
    }
    for (const h of s.handles ?? []) others.push(sc(...h[0]), sc(...h[1]));
    (s.tangents ?? []).forEach((t, i) => others.push(sc(s.keys[i].x + t[0] / 3, s.keys[i].y + t[1] / 3)));
    return { keys, others, scale: view.scale, offset: view.offset, left: r.left, top: r.top, width: r.width, height: r.height };
  });
const toScreen = (info, x, y) => [info.left + info.offset.x + x * info.scale, info.top + info.offset.y + y * info.scale];
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
/** Keys whose centre nothing else lies on: a press there picks that key. */
function isolatedKeys(info) {
  const out = [];
  info.keys.forEach((k, i) => {
    const near = info.keys.some((q, j) => j !== i && dist(k, q) < 14) || info.others.some((q) => dist(k, q) < 14);
    const inside = k[0] > info.left + 4 && k[0] < info.left + info.width - 4 && k[1] > info.top + 4 && k[1] < info.top + info.height - 4;
    if (!near && inside) out.push(i);
  });
  return out;
}
/** A world point of empty board: far from every key, knob and handle. */
function emptyPoint(info) {
  // On the board, and on the canvas (a fitted view may show another part of the world).
  const onCanvas = ([x, y]) => x > info.left + 4 && x < info.left + info.width - 4 && y > info.top + 4 && y < info.top + info.height - 4;
  for (let tries = 0; tries < 40; tries++) {
    const w = [round(40 + rng() * 880), round(40 + rng() * 520)];
    const s = toScreen(info, ...w);
    if (onCanvas(s) && info.keys.every((k) => dist(k, s) > 18) && info.others.every((k) => dist(k, s) > 16)) return { w, s };
  }
  return null;
}

/** The fewest keys of a scene: closed 3 points (a closed Bézier of 2 keys has 6), open 2
 *  (an unclamped B-spline 4). */
const minKeys = (s) => (s.closed ? (s.kind === "bezier" ? 2 : 3) : s.kind === "bspline" && !s.clamped ? 4 : 2);
const xy = (s) => s.keys.map((k) => [k.x, k.y]);
const b64 = (text) => Buffer.from(text, "utf8").toString("base64url");

// ---------------------------------------------------------------- scene documents

const EASES = ["linear", "smoothstep", "quad-in", "cubic-in-out", "back-out", "elastic-out", "bounce-in-out", "expo-in",
  { cubicBezier: [0.25, 0.1, 0.25, 1] }, { steps: 4 }];

/** A valid scene document in the exported form, small. */
function randomDoc() {
  const kind = pick(["linear", "catmull-rom", "natural", "bspline", "hermite"]);
  const closed = chance(0.35);
  const n = (closed ? 3 : 2) + int(6);
  const points = Array.from({ length: n }, () => [round(60 + rng() * 840), round(60 + rng() * 480)]);
  const path = { kind, points, closed };
  if (kind === "catmull-rom") Object.assign(path, { alpha: pick([0, 0.5, 1]), tension: round(pick([-0.5, 0, 0.25, 0.5]), 2) });
  if (kind === "bspline") path.clamped = true;
  if (kind === "hermite") path.tangents = points.map(() => [round(rng() * 600 - 300), round(rng() * 600 - 300)]);
  const duration = round(0.5 + rng() * 20);
  const animation = {
    path,
    duration,
    speed: pick(["keyed", "constant"]),
    ease: pick(EASES),
    loop: pick(["once", "repeat", "pingpong"]),
    orient: pick(["fixed", "path"]),
    rotations: points.map(() => round(rng() * 6 - 3, 3)),
    channels: { scale: points.map(() => round(0.5 + rng() * 1.5, 2)) },
  };
  if (kind !== "bspline" && chance(0.3)) {
    const m = closed ? n : n - 1;
    const cuts = Array.from({ length: m - 1 }, (_, i) => (i + 1) / m + (rng() - 0.5) / (3 * m)).sort((a, b) => a - b);
    animation.keyTimes = [0, ...cuts.map((c) => round(c * duration, 3)), duration];
  }
  const doc = { format: "inbetween-scene", version: 1, animation };
  if (chance(0.3)) doc.title = `model scene ${int(1000)}`;
  return JSON.parse(JSON.stringify(doc)); // as the file holds it (no -0)
}

/** A linear scene with many keys in a corner of the board, as exported. */
function manyKeysDoc(n) {
  const points = Array.from({ length: n }, (_, i) => [40 + (i % 100) * 2, 40 + Math.floor(i / 100) * 2]);
  return {
    format: "inbetween-scene",
    version: 1,
    animation: {
      path: { kind: "linear", points, closed: false },
      duration: 10,
      speed: "keyed",
      ease: "linear",
      loop: "repeat",
      orient: "fixed",
      rotations: points.map(() => 0),
      channels: { scale: points.map(() => 1) },
    },
  };
}
const pretty = (doc) => Buffer.byteLength(JSON.stringify(doc, null, 2));
/** The fewest keys whose exported document is at least `bytes` long. */
function keysFor(bytes) {
  let lo = 2, hi = 20000;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (pretty(manyKeysDoc(mid)) >= bytes) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}
/** A small scene whose exported document is `margin` bytes under the limit: a long title. */
function nearLimitDoc(margin) {
  const doc = randomDoc();
  doc.title = "";
  doc.title = "near the limit ".repeat(Math.ceil(LIMIT / 15)).slice(0, LIMIT - margin - pretty(doc));
  return doc;
}

/** Texts of share links the page cannot read, each with what is wrong. */
function brokenLinks() {
  const ok = { format: "inbetween-scene", version: 1, animation: { path: { kind: "linear", points: [[100, 100], [700, 400]] }, duration: 2 } };
  return [
    ["bad base64", "%%%notbase64!"],
    ["bad base64", "@@@@"],
    ["not JSON", b64("{oops, not json")],
    ["not JSON", b64(JSON.stringify(ok)).slice(0, 40)],
    ["wrong format", b64(JSON.stringify({ ...ok, format: "other-app" }))],
    ["wrong version", b64(JSON.stringify({ ...ok, version: 7 }))],
    ["invalid numbers", b64(JSON.stringify(ok).replace("700", "1e999"))],
    ["invalid numbers", b64(JSON.stringify({ ...ok, animation: { ...ok.animation, duration: -3 } }))],
    ["invalid animation", b64(JSON.stringify({ ...ok, animation: { ...ok.animation, path: { kind: "linear", points: [[1, 2]] } } }))],
  ];
}

/** Files the page must refuse. */
function brokenFiles() {
  const ok = { format: "inbetween-scene", version: 1, animation: { path: { kind: "natural", points: [[100, 100], [300, 400], [600, 150]] }, duration: 3 } };
  return [
    ["not JSON", "{ not json"],
    ["empty", ""],
    ["wrong format", JSON.stringify({ ...ok, format: "svg" })],
    ["wrong version", JSON.stringify({ ...ok, version: 99 })],
    ["negative duration", JSON.stringify({ ...ok, animation: { ...ok.animation, duration: -1 } })],
    ["infinite number", JSON.stringify(ok).replace("300", "1e999")],
    ["3D points", JSON.stringify({ ...ok, animation: { ...ok.animation, path: { kind: "linear", points: [[0, 0, 0], [1, 1, 1]] } } })],
    ["title not text", JSON.stringify({ ...ok, title: 5 })],
    ["array", "[1, 2, 3]"],
  ];
}

/** Saved entries that cannot be read. */
const garbage = (savedText) => [
  "{{{ corrupted",
  (savedText ?? '{"format":"inbetween-scene","version":1,"animation":{"path"').slice(0, 37),
  JSON.stringify({ format: "inbetween-scene", version: 2, animation: {} }),
  JSON.stringify({ format: "inbetween-scene", version: 1, animation: { path: { kind: "linear", points: [[0, 0]] }, duration: 1 } }),
];

/** Every value in `sub` is in `doc` at the same place (the file's fields survive an import). */
function subset(sub, doc, path = "") {
  if (typeof sub !== "object" || sub === null) return isDeepStrictEqual(sub, doc) ? null : `${path}: page ${short(doc)}, file ${short(sub)}`;
  if (typeof doc !== "object" || doc === null) return `${path}: page ${short(doc)}, file ${short(sub)}`;
  for (const k of Object.keys(sub)) {
    const d = subset(sub[k], doc[k], `${path}.${k}`);
    if (d) return d;
  }
  return null;
}

// ---------------------------------------------------------------- the model

/** What the person should see and what must be kept. Scenes are { raw?, doc }. */
const M = {
  cur: null,
  undo: [],
  redo: [],
  /** The autosaved entry: null, { doc } (a scene the page wrote) or { text, invalid: true }. */
  saved: null,
  /** The recovery slot: null or { text, reason, valid }. */
  recovery: null,
  // A Recover marks the scene it brought back (`entry.recovered = { text, reason, seq }`):
  // Undo back past it puts the text in the slot again, Redo of it empties the slot again
  // (when saved). While storage is full the text is owed to the slot, put there at the next
  // save that works.
  owed: [],
  recoverSeq: 0,
  recoveryAlt: null, // a recovery slot the page may write instead (see wrote)
  recoverStale: false, // another tab filled the slot: tab A shows it after its next load
  full: false, // setItem throws
  unsaved: false, // a save failed since the last one that worked
  stale: false, // another tab wrote the saved entry after tab A's last save
  links: [], // share links made: { data, doc }
  defaultDoc: null,
  obs: null, // the last observation of tab A
  savedText: null, // the saved entry's exact text at the last observation
};
const HISTORY_LIMIT = 500;
const savedDoc = () => (M.saved && !M.saved.invalid ? M.saved.doc : null);
/** The scene a load shows when nothing else is asked for: the saved one, else the default. */
const loadDoc = () => savedDoc() ?? M.defaultDoc;

function pushUndo(entry) {
  M.undo.push(entry);
  if (M.undo.length > HISTORY_LIMIT) M.undo.shift();
}

/** Tab A's scene became `obs` by an edit the person made. */
function edited(obs, what) {
  pushUndo(M.cur);
  M.redo = [];
  M.cur = { raw: obs.raw, doc: obs.doc };
  wrote(obs, what);
}

/** The texts owed to the recovery slot go there (storage took them): the latest Recover's last. */
function resolveOwed() {
  if (!M.owed.length) return;
  const last = M.owed.reduce((a, b) => (b.seq > a.seq ? b : a));
  M.recovery = { text: last.text, reason: last.reason, valid: true };
  M.owed = [];
}

/** Tab A tried to save its scene (an edit, undo or redo). */
function wrote(obs, what) {
  if (obs.size > LIMIT) fail("size", `${what}: the scene is ${obs.size} bytes as exported, over the 256 KB limit`);
  if (M.full) {
    M.unsaved = true;
    // A clamped number's note may stand in its place: the rules ask #status for both.
    const note = /^(Duration|Scale|Angle): must be/.test(obs.status);
    if (!note && (!obs.statusError || !/^Not saved:/.test(obs.status))) fail("not-saved", `${what} while storage is full: #status should start "Not saved:", is ${short(obs.status)}`);
  } else {
    // Another tab's save that tab A never saw may be kept for Recover before it is
    // overwritten (not required by the rules, and no work is lost by it): allowed.
    if (M.stale && M.savedText !== null) M.recoveryAlt = { text: M.savedText, reason: "other tab", valid: true };
    M.saved = { doc: obs.doc };
    M.unsaved = false;
    M.stale = false;
    resolveOwed();
  }
}

/** The comparisons made after every step. */
function checkAll(p, obs, what) {
  if (p.errors.length) fail("pageerror", `${what}: uncaught page errors: ${p.errors.join(" | ")}`);
  // The frame counter moves on: checked over windows of at least a second, without waiting.
  if (obs.frames > (p.lastFrames ?? -1)) [p.lastFrames, p.lastFrameAt] = [obs.frames, obs.now];
  else if (obs.now - p.lastFrameAt > 1000) fail("frames", `${what}: the frame counter stopped at ${obs.frames} for ${Math.round(obs.now - p.lastFrameAt)} ms`);
  if (obs.hash.startsWith("#scene=")) fail("hash", `${what}: the address keeps the scene link (${short(obs.hash)})`);
  const d = diff(obs.doc, M.cur.doc);
  if (d) fail("scene", `${what}: the scene is not the model's: ${d}`);
  if (M.cur.raw && obs.raw !== M.cur.raw) fail("scene-exact", `${what}: the scene is not exactly the one expected: ${diff(obs.scene, JSON.parse(M.cur.raw))}`);
  if (obs.undoDisabled !== (M.undo.length === 0)) fail("undo-button", `${what}: Undo is ${obs.undoDisabled ? "disabled" : "enabled"} with ${M.undo.length} edits to undo`);
  if (obs.redoDisabled !== (M.redo.length === 0)) fail("redo-button", `${what}: Redo is ${obs.redoDisabled ? "disabled" : "enabled"} with ${M.redo.length} edits to redo`);
  // The autosaved entry.
  if (M.saved === null) {
    if (obs.saved !== null) fail("saved", `${what}: nothing should be saved yet, inbetween.scene holds ${short(obs.saved)}`);
  } else if (M.saved.invalid) {
    if (obs.saved !== M.saved.text) fail("saved", `${what}: the unreadable saved entry must stay as it was until an edit, now ${short(obs.saved)}`);
  } else {
    let parsed = null;
    try {
      parsed = JSON.parse(obs.saved);
    } catch {
      // reported below
    }
    const ds = diff(parsed, M.saved.doc);
    if (ds) fail("saved", `${what}: inbetween.scene is not the scene last saved: ${ds}`);
  }
  // The recovery slot and its button.
  if (M.recoveryAlt) {
    const alt = M.recoveryAlt;
    M.recoveryAlt = null;
    try {
      const r = JSON.parse(obs.recovery);
      if (r.text === alt.text && r.reason === alt.reason) M.recovery = alt;
    } catch {
      // the model's own expectation is checked below
    }
  }
  if (M.recovery === null) {
    if (obs.recovery !== null) fail("recovery", `${what}: the recovery slot should be empty, holds ${short(obs.recovery)}`);
  } else {
    let r = null;
    try {
      r = JSON.parse(obs.recovery);
    } catch {
      // reported below
    }
    if (!r || r.text !== M.recovery.text || r.reason !== M.recovery.reason) {
      fail("recovery", `${what}: inbetween.recovery should hold { text: ${short(M.recovery.text)}, reason: "${M.recovery.reason}" }, holds ${short(obs.recovery)}`);
    }
  }
  if (!M.recoverStale && (obs.recover === true) !== (M.recovery !== null)) {
    fail("recover-button", `${what}: #recover is ${obs.recover === null ? "missing" : obs.recover ? "shown" : "hidden"} while the recovery slot is ${M.recovery ? "full" : "empty"}`);
  }
  // #save-state: "not saved" after a failed save, "saved" when the screen equals the store.
  if (!M.stale) {
    const same = isDeepStrictEqual(obs.doc, savedDoc());
    const want = M.unsaved ? (same && M.full ? null : "not saved") : same ? "saved" : null;
    if (want && obs.saveState !== want) fail("save-state", `${what}: #save-state should say "${want}", says ${short(obs.saveState)}`);
  }
  if (!M.cur.raw) M.cur = { raw: obs.raw, doc: obs.doc };
  M.obs = obs;
  M.savedText = obs.saved;
}

// ---------------------------------------------------------------- actions on tab A

let A; // the main tab
let context;

/** Observe tab A after an action. */
const settle = () => observe(A);
/** The share of cheap actions done through the page's handlers in one call (see __modelAct). */
const FAST = 0.7;
const fast = () => chance(FAST);

/**
 * The size band of an edit: "apply" (must be applied), "refuse" (must be refused: it
 * certainly passes the limit) or "either" near the limit. A switch to Bézier adds two
 * handles per segment: at least 50 bytes each as exported, at most six times the scene.
 */
function band(toBezier = false) {
  const size = M.obs.size;
  if (toBezier) {
    const n = M.obs.scene.keys.length;
    return size + (2 * n - 3) * 50 > LIMIT ? "refuse" : 6 * size < LIMIT - 8192 ? "apply" : "either";
  }
  return size < LIMIT - 8192 ? "apply" : "either";
}

/**
 * The common end of an edit: `expect` is "change", "same" or a band; `verify(obs)` checks
 * the details of an applied edit and returns an error text or null.
 */
function finishEdit(obs, what, expect, verify = () => null) {
  const changed = obs.raw !== M.obs.raw;
  if (changed) {
    if (expect === "same" || expect === "refuse") fail("edit", `${what}: should not have changed the scene: ${diff(obs.doc, M.obs.doc)}`);
    const bad = verify(obs);
    if (bad) fail("edit", `${what}: ${bad}`);
    edited(obs, what);
  } else {
    if (expect === "change" || expect === "apply") fail("edit", `${what}: was not applied (status ${short(obs.status)})`);
    if (expect === "either" || expect === "refuse") {
      if (!obs.statusError || !/(^|Not saved: .* )That edit would make the scene larger than 256 KB/.test(obs.status)) {
        fail("size", `${what}: refused near the size limit (${M.obs.size} bytes) without the message "That edit would make the scene larger than 256 KB …", status ${short(obs.status)}`);
      }
    }
  }
  checkAll(A, obs, what);
}

/** Select key `i` (as the store holds it) and focus the canvas, in one call. */
async function selectKey(p, i) {
  await p.evaluate((i) => {
    window.inbetween.store.selected = i;
    document.getElementById("stage").focus();
  }, i);
}

const edits = {
  async nudge() {
    const s = M.obs.scene;
    const i = int(s.keys.length);
    const key = pick(["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"]);
    const shift = chance(0.3);
    const quick = fast();
    const what = `nudge key ${i} ${shift ? "Shift+" : ""}${key}${quick ? " (in page)" : ""}`;
    act(what);
    let obs;
    if (quick) obs = await observe(A, { select: i, key, shift });
    else {
      await selectKey(A, i);
      await A.keyboard.press(`${shift ? "Shift+" : ""}${key}`);
      obs = await settle();
    }
    const step = (shift ? 10 : 1) / M.obs.scale;
    const [dx, dy] = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[key];
    finishEdit(obs, what, band(), (o) => {
      const k = o.scene.keys[i];
      if (o.scene.keys.length !== s.keys.length) return `the key count changed to ${o.scene.keys.length}`;
      if (Math.abs(k.x - (s.keys[i].x + dx)) > 1e-9 || Math.abs(k.y - (s.keys[i].y + dy)) > 1e-9) return `key ${i} is at ${k.x},${k.y}, not moved by ${dx},${dy}`;
      if (o.scene.keys.some((q, j) => j !== i && (q.x !== s.keys[j].x || q.y !== s.keys[j].y))) return "another key moved";
      return null;
    });
  },

  async drag() {
    const info = await stageInfo(A);
    const iso = isolatedKeys(info);
    if (!iso.length) return edits.nudge();
    const i = pick(iso);
    const s = M.obs.scene;
    const to = [round(40 + rng() * 880), round(40 + rng() * 520)];
    const what = `drag key ${i} to ${to}`;
    act(what);
    const from = info.keys[i];
    const target = toScreen(info, ...to);
    await A.mouse.move(from[0], from[1]);
    await A.mouse.down();
    await A.mouse.move(target[0], target[1], { steps: 3 });
    await A.mouse.up();
    const obs = await settle(what);
    finishEdit(obs, what, band(), (o) => {
      const k = o.scene.keys[i];
      if (o.scene.keys.length !== s.keys.length) return `the key count changed to ${o.scene.keys.length}`;
      if (Math.hypot(k.x - to[0], k.y - to[1]) > 1.5 / info.scale) return `key ${i} is at ${k.x},${k.y}, not at the drop point ${to}`;
      return null;
    });
  },

  async add() {
    const info = await stageInfo(A);
    const at = emptyPoint(info);
    if (!at) return edits.nudge();
    const s = M.obs.scene;
    // Off the curve with a key selected, a click deselects it and adds nothing.
    // (A key the last click appended stays selected and the next click appends again.)
    const { selected, onCurve, appended } = await A.evaluate((w) => {
      const { store, view, editor } = window.inbetween;
      return { selected: store.selected, onCurve: store.curve.nearest(w).distance * view.scale <= 10, appended: editor.appended };
    }, at.w);
    if (selected >= 0 && !onCurve && selected !== appended) {
      const what = `click empty canvas at ${at.w} with key ${selected} selected (deselects)`;
      act(what);
      await A.mouse.click(at.s[0], at.s[1]);
      const obs = await settle(what);
      finishEdit(obs, what, "same");
      const now = await A.evaluate(() => window.inbetween.store.selected);
      if (now !== -1) fail("edit", `${what}: key ${now} is still selected`);
      return;
    }
    const what = `click the canvas at ${at.w} (add a key)`;
    act(what);
    await A.mouse.click(at.s[0], at.s[1]);
    const obs = await settle(what);
    finishEdit(obs, what, band(), (o) => {
      const keys = xy(o.scene);
      if (keys.length !== s.keys.length + 1) return `${keys.length} keys, expected ${s.keys.length + 1}`;
      const j = keys.findIndex((k) => Math.hypot(k[0] - at.w[0], k[1] - at.w[1]) <= 12 / info.scale);
      if (j < 0) return "no key where the canvas was clicked";
      if (o.scene.kind !== "bezier" && !isDeepStrictEqual(keys.filter((_, m) => m !== j), xy(s))) return "the other keys moved";
      return null;
    });
  },

  async delete() {
    const s = M.obs.scene;
    const i = int(s.keys.length);
    const key = pick(["Delete", "Backspace"]);
    const can = s.keys.length > minKeys(s);
    const quick = fast();
    const what = `${key} key ${i} of ${s.keys.length}${can ? "" : " (at the minimum)"}${quick ? " (in page)" : ""}`;
    act(what);
    let obs;
    if (quick) obs = await observe(A, { select: i, key });
    else {
      await selectKey(A, i);
      await A.keyboard.press(key);
      obs = await settle();
    }
    finishEdit(obs, what, can ? band() : "same", (o) => {
      const want = xy(s).filter((_, j) => j !== i);
      return isDeepStrictEqual(xy(o.scene), want) ? null : `the keys are not the old ones without key ${i}`;
    });
  },

  async kind() {
    const s = M.obs.scene;
    const kind = pick(KINDS.filter((k) => k !== s.kind));
    const quick = fast();
    const what = `kind ${s.kind} → ${kind}${quick ? " (in page)" : ""}`;
    act(what);
    const bez0 = await A.evaluate(() => [...window.inbetween.store.curve.toBezier()]);
    let obs;
    if (quick) obs = await observe(A, { change: "#kind", value: kind });
    else {
      await A.selectOption("#kind", kind);
      obs = await settle();
    }
    const applied = obs.raw !== M.obs.raw;
    // To Bézier the curve stays exactly (toBezier() equal); other switches keep the keys or,
    // where the conversion is exact, the curve.
    const bez1 = applied ? await A.evaluate(() => [...window.inbetween.store.curve.toBezier()]) : null;
    const worst = bez1?.length === bez0.length ? Math.max(0, ...bez1.map((v, j) => Math.abs(v - bez0[j]))) : Infinity;
    const sameCurve = worst <= 1e-9 * Math.max(1, ...bez0.map(Math.abs));
    // A closed Bézier of 2 keys has no closed curve of 2 points in any other kind.
    if (s.closed && s.keys.length < 3 && kind !== "bezier") {
      if (!obs.statusError) fail("kind", `${what}: refused without an error in #status`);
      return finishEdit(obs, what, "same");
    }
    finishEdit(obs, what, band(kind === "bezier"), (o) => {
      if (o.scene.kind !== kind) return `the kind is ${o.scene.kind}`;
      if (kind !== "bezier" && !sameCurve && !isDeepStrictEqual(xy(o.scene), xy(s))) return "neither the keys nor the curve were kept";
      return null;
    });
    if (applied && kind === "bezier" && !sameCurve) fail("kind-curve", `${what}: the Bézier's toBezier() differs from the old curve's by ${worst}`);
  },

  async closed() {
    const s = M.obs.scene;
    const refused = !s.closed && s.keys.length < 3 && s.kind !== "bezier";
    const quick = fast();
    const what = `${s.closed ? "untick" : "tick"} Closed with ${s.keys.length} keys (${s.kind})${quick ? " (in page)" : ""}`;
    act(what);
    let obs;
    if (quick) obs = await observe(A, { click: "#closed" });
    else {
      await A.click("#closed", FORCE);
      obs = await settle();
    }
    if (refused && !obs.statusError) fail("closed", `${what}: refused without an error in #status`);
    if (obs.closedBox !== obs.scene.closed) fail("closed", `${what}: the box shows ${obs.closedBox}, the scene's closed is ${obs.scene.closed}`);
    finishEdit(obs, what, refused ? "same" : band(), (o) => {
      if (o.scene.closed === s.closed) return "closed did not change";
      return isDeepStrictEqual(xy(o.scene), xy(s)) ? null : "the keys moved";
    });
  },

  async duration() {
    const s = M.obs.scene;
    const kind = pick(["in", "in", "in", "high", "low", "empty"]);
    let text;
    let want;
    if (kind === "in") {
      do want = round(0.1 + rng() * pick([10, 100, 3599.9]));
      while (want === s.duration || want < 0.1);
      text = String(want);
    } else if (kind === "high") {
      want = 3600;
      text = String(pick([3600.5, 5000, 1e6]));
    } else if (kind === "low") {
      want = 0.1;
      text = String(pick([0.05, 0, -2]));
    } else {
      want = s.duration;
      text = "";
    }
    if ((kind === "high" || kind === "low") && want === s.duration) return edits.nudge();
    const quick = fast();
    const what = `duration ${short(text)} (${kind})${quick ? " (in page)" : ""}`;
    act(what);
    let obs;
    if (quick) obs = await observe(A, { change: "#duration", value: text });
    else {
      await A.fill("#duration", text);
      await A.press("#duration", "Tab");
      obs = await settle();
    }
    if (Number(obs.duration) !== obs.scene.duration || obs.duration === "") fail("duration-field", `${what}: the field shows ${short(obs.duration)}, the duration in force is ${obs.scene.duration}`);
    // With storage full, #status may say "Not saved:" instead (the rules ask for both).
    const unsavedNote = M.full && obs.raw !== M.obs.raw && /^Not saved:/.test(obs.status);
    if (kind !== "in" && !unsavedNote && (!obs.statusError || !/Duration/.test(obs.status) || (kind !== "empty" && !obs.status.includes(`set to ${want}`)))) {
      fail("duration-message", `${what}: #status should say why (e.g. "Duration: must be between 0.1 and 3600 s; set to ${want}."), says ${short(obs.status)}`);
    }
    finishEdit(obs, what, kind === "empty" ? "same" : band(), (o) => (o.scene.duration === want ? null : `the duration is ${o.scene.duration}, expected ${want}`));
  },

  async ease() {
    const s = M.obs.scene;
    const gallery = chance(0.4);
    const options = await A.evaluate((gallery) =>
      gallery ? [...document.querySelectorAll("#ease-gallery button")].map((b) => b.dataset.ease) : [...document.getElementById("ease").options].map((o) => o.value), gallery);
    const choices = options.map((v, i) => [v, i]).filter(([v]) => !isDeepStrictEqual(JSON.parse(v), s.ease));
    const [value, index] = pick(choices);
    const what = `ease ${value} (${gallery ? "gallery" : "menu"})`;
    act(what);
    if (gallery) {
      if (!(await A.evaluate(() => document.querySelector("details.gallery").open))) await A.click("details.gallery > summary", FORCE);
      await A.locator("#ease-gallery button").nth(index).click(FORCE);
    } else {
      await A.selectOption("#ease", value);
    }
    const obs = await settle(what);
    finishEdit(obs, what, band(), (o) => (isDeepStrictEqual(o.scene.ease, JSON.parse(value)) ? null : `the ease is ${short(o.scene.ease)}`));
  },

  async timing() {
    const s = M.obs.scene;
    const field = pick(["speed", "loop", "orient"]);
    const quick = fast();
    let check;
    let what;
    let obs;
    if (field === "orient") {
      const want = s.orient === "path" ? "fixed" : "path";
      what = `orient → ${want}`;
      act(what);
      if (quick) obs = await observe(A, { click: "#orient" });
      else await A.click("#orient", FORCE);
      check = (o) => (o.scene.orient === want ? null : `orient is ${o.scene.orient}`);
    } else {
      const want = pick((field === "speed" ? ["keyed", "constant"] : ["once", "repeat", "pingpong"]).filter((v) => v !== s[field]));
      what = `${field} → ${want}${quick ? " (in page)" : ""}`;
      act(what);
      if (quick) obs = await observe(A, { change: `#${field}`, value: want });
      else await A.selectOption(`#${field}`, want);
      check = (o) => (o.scene[field] === want ? null : `${field} is ${o.scene[field]}`);
    }
    obs ??= await settle();
    finishEdit(obs, what, band(), check);
  },

  async key() {
    const info = await stageInfo(A);
    const iso = isolatedKeys(info);
    if (!iso.length) return edits.nudge();
    const i = pick(iso);
    const s = M.obs.scene;
    const field = pick(["scale", "scale", "angle"]);
    let text;
    let want;
    let kind = "in";
    if (field === "angle") {
      want = round(rng() * 1440 - 720);
      text = String(want);
    } else {
      kind = pick(["in", "in", "high", "low", "empty"]);
      if (kind === "in") do want = round(0.1 + rng() * 9.9, 2);
        while (want === s.keys[i].scale || want < 0.1);
      if (kind === "high") [want, text] = [10, String(pick([25, 10.5, 1e9]))];
      if (kind === "low") [want, text] = [0.1, String(pick([0.01, 0, -3]))];
      if (kind === "empty") [want, text] = [s.keys[i].scale, ""];
      text ??= String(want);
      if (kind !== "empty" && want === s.keys[i].scale) return edits.nudge();
    }
    const what = `key ${i} ${field} ${short(text)} (${kind})`;
    act(what);
    await A.mouse.click(info.keys[i][0], info.keys[i][1]); // selects it
    await A.fill(`#key-${field}`, text);
    await A.press(`#key-${field}`, "Tab");
    const obs = await settle(what);
    const shown = await A.evaluate((f) => document.getElementById(`key-${f}`).value, field);
    const k = obs.scene.keys[i];
    const inForce = field === "angle" ? (k.angle * 180) / Math.PI : k.scale;
    if (shown === "" || Math.abs(Number(shown) - inForce) > (field === "angle" ? 0.051 : 1e-12)) fail("key-field", `${what}: #key-${field} shows ${short(shown)}, the key's ${field} in force is ${inForce}`);
    const unsavedNote = M.full && obs.raw !== M.obs.raw && /^Not saved:/.test(obs.status);
    if (kind !== "in" && !unsavedNote && (!obs.statusError || !/Scale/.test(obs.status))) fail("scale-message", `${what}: #status should say why, says ${short(obs.status)}`);
    finishEdit(obs, what, kind === "empty" ? "same" : band(), (o) => {
      const v = field === "angle" ? (o.scene.keys[i].angle * 180) / Math.PI : o.scene.keys[i].scale;
      return Math.abs(v - want) <= 1e-9 ? null : `key ${i}'s ${field} is ${v}, expected ${want}`;
    });
  },

  async retime() {
    const marks = await A.evaluate(() => {
      document.getElementById("stage").scrollIntoView({ block: "start" });
      return [...document.querySelectorAll("#marks .mark:not(.fixed)")].map((m) => {
        const r = m.getBoundingClientRect();
        return [r.left + r.width / 2, r.top + r.height / 2];
      });
    });
    if (!marks.length) return edits.nudge();
    const j = int(marks.length);
    const dx = (chance(0.5) ? -1 : 1) * (15 + int(100));
    const what = `drag key-time mark ${j + 1} by ${dx} px`;
    act(what);
    const [x, y] = marks[j];
    await A.mouse.move(x, y);
    await A.mouse.down();
    await A.mouse.move(x + dx, y, { steps: 3 });
    await A.mouse.up();
    const obs = await settle(what);
    // A mark already against its neighbour may not move: either is right, but once.
    finishEdit(obs, what, obs.raw === M.obs.raw ? "same" : band(), (o) => (isDeepStrictEqual(xy(o.scene), xy(M.obs.scene)) ? null : "the keys moved"));
  },

  async tension() {
    const s = M.obs.scene;
    if (s.kind !== "catmull-rom") return edits.kind();
    let want;
    do want = Math.round(rng() * 40 - 20) / 20;
    while (want === s.tension);
    const what = `tension → ${want}`;
    act(what);
    await A.fill("#tension", String(want));
    const obs = await settle(what);
    finishEdit(obs, what, band(), (o) => (o.scene.tension === want ? null : `tension is ${o.scene.tension}`));
  },
};

// ---------------------------------------------------------------- other actions

async function undo() {
  const how = M.undo.length && chance(0.5) ? "click" : "Ctrl+Z";
  const quick = fast();
  const what = `undo (${how}${quick ? " in page" : ""}, ${M.undo.length} to undo)`;
  act(what);
  let obs;
  if (quick) obs = await observe(A, how === "click" ? { click: "#undo" } : { key: "z", ctrl: true });
  else {
    if (how === "click") await A.click("#undo", FORCE);
    else {
      await A.focus("#stage");
      await A.keyboard.press(`${MOD}+z`);
    }
    obs = await observe(A);
  }
  if (M.undo.length) {
    const left = M.cur;
    M.redo.push(M.cur);
    M.cur = M.undo.pop();
    wrote(obs, what);
    // Back past a Recover: its text is kept for Recover again (owed while storage is full).
    if (left.recovered) {
      M.owed.push(left.recovered);
      if (!M.full) resolveOwed();
    }
  }
  checkAll(A, obs, what);
}

async function redo() {
  const how = M.redo.length && chance(0.4) ? "click" : pick(["Ctrl+Shift+Z", "Ctrl+Y"]);
  const quick = fast();
  const what = `redo (${how}${quick ? " in page" : ""}, ${M.redo.length} to redo)`;
  act(what);
  let obs;
  if (quick) obs = await observe(A, how === "click" ? { click: "#redo" } : how === "Ctrl+Y" ? { key: "y", ctrl: true } : { key: "Z", ctrl: true, shift: true });
  else {
    if (how === "click") await A.click("#redo", FORCE);
    else {
      await A.focus("#stage");
      await A.keyboard.press(how === "Ctrl+Y" ? `${MOD}+y` : `${MOD}+Shift+z`);
    }
    obs = await observe(A);
  }
  if (M.redo.length) {
    pushUndo(M.cur);
    M.cur = M.redo.pop();
    wrote(obs, what);
    // The Recover again: the slot is emptied of its text once saved; nothing is owed.
    const rec = M.cur.recovered;
    if (rec) {
      M.owed = M.owed.filter((o) => o !== rec);
      if (!M.full && M.recovery?.text === rec.text) M.recovery = null;
    }
  }
  checkAll(A, obs, what);
}

/** What a load with no link must show, from the saved entry; updates the model. */
function loaded(obs, what) {
  M.recoverStale = false;
  M.owed = []; // (the saved entry holds the scene made from the recovered one)
  M.undo = [];
  M.redo = [];
  M.unsaved = false;
  M.stale = false;
  if (M.saved?.invalid) {
    M.cur = { doc: M.defaultDoc };
    M.recovery = { text: M.saved.text, reason: "unreadable", valid: false };
    if (!obs.statusError || !/^The saved scene could not be read/.test(obs.status)) fail("unreadable", `${what}: #status should start "The saved scene could not be read", is ${short(obs.status)}`);
  } else {
    M.cur = { doc: loadDoc() };
  }
}

async function reload() {
  const how = chance(0.7) ? "reload" : "goto";
  const what = `${how} the page`;
  act(what);
  if (how === "reload") await A.reload();
  else await A.goto(A.url().split("#")[0]);
  await ready(A);
  const obs = await observe(A);
  loaded(obs, what);
  checkAll(A, obs, what);
}

async function share() {
  const quick = fast();
  const what = `share${quick ? " (in page)" : ""}`;
  act(what);
  const href = M.obs.href;
  if (!quick) await A.click("#share", FORCE);
  const obs = await observe(A, quick ? { click: "#share" } : null);
  const url = obs.shareUrl;
  if (obs.hash !== "" || obs.href !== href) fail("share-address", `${what}: the address changed from ${short(href)} to ${short(obs.href)}`);
  const m = url.match(/^(.*)#scene=(.+)$/);
  if (!m || m[1] !== href.split("#")[0]) fail("share", `${what}: #share-url is ${short(url)}`);
  let doc = null;
  try {
    doc = JSON.parse(Buffer.from(m[2], "base64url").toString("utf8"));
  } catch (e) {
    fail("share", `${what}: the link does not decode: ${e.message}`);
  }
  const d = diff(doc, M.cur.doc);
  if (d) fail("share", `${what}: the link's scene is not the one on screen: ${d}`);
  if (!M.links.some((l) => l.data === m[2])) M.links.push({ data: m[2], doc });
  if (M.links.length > 40) M.links.shift();
  checkAll(A, obs, what);
}

/** A link from those shared, whose scene is neither on screen nor saved. */
function freshLink() {
  const ok = M.links.filter((l) => !isDeepStrictEqual(l.doc, M.cur.doc) && !isDeepStrictEqual(l.doc, savedDoc()) && !isDeepStrictEqual(l.doc, loadDoc()));
  return ok.length ? pick(ok) : null;
}

/** Storage entries, exactly. */
const storageNow = (p) => p.evaluate(() => [localStorage.getItem("inbetween.scene"), localStorage.getItem("inbetween.recovery")]);

/** Wait after a hashchange until the page has taken the link (or 2 s). */
async function hashTaken(p, raw) {
  await p.waitForFunction((raw) => location.hash === "" || JSON.stringify(window.inbetween.store.scene) !== raw, raw, { timeout: 2000 }).catch(() => {});
}

async function link() {
  const l = freshLink();
  if (!l) return share();
  // On load (a new address) or while open (only the hash changes: hashchange).
  const onLoad = chance(0.5) || !isDeepStrictEqual(M.cur.doc, savedDoc());
  const what = `open a shared link ${onLoad ? "on load" : "by hashchange"} (${l.doc.animation.path.kind}, ${l.doc.animation.path.points.length} points)`;
  act(what);
  const savedBefore = M.savedText;
  if (onLoad) {
    await A.goto(`${env.url}?step=${step}#scene=${l.data}`);
    await ready(A);
    M.recoverStale = false;
    M.undo = [{ doc: loadDoc() }];
    M.redo = [];
    M.owed = [];
  } else {
    await A.goto(`${A.url().split("#")[0]}#scene=${l.data}`);
    await hashTaken(A, M.obs.raw);
    pushUndo(M.cur);
    M.redo = [];
    resolveOwed(); // then the link's own displaced scene takes the slot
  }
  const obs = await observe(A);
  M.cur = { doc: l.doc };
  M.saved = { doc: l.doc };
  M.unsaved = false;
  M.stale = false;
  if (savedBefore !== null) M.recovery = { text: savedBefore, reason: "link", valid: true };
  checkAll(A, obs, what);
}

async function badLink() {
  const [why, data] = pick(brokenLinks());
  const onLoad = chance(0.5) || !isDeepStrictEqual(M.cur.doc, savedDoc());
  const what = `open a broken link (${why}) ${onLoad ? "on load" : "by hashchange"}`;
  act(what);
  const before = await storageNow(A);
  if (onLoad) {
    await A.goto(`${env.url}?step=${step}#scene=${data}`);
    await ready(A);
    M.recoverStale = false;
    M.undo = [];
    M.redo = [];
    M.owed = [];
    M.cur = { doc: loadDoc() };
  } else {
    await A.goto(`${A.url().split("#")[0]}#scene=${data}`);
    await hashTaken(A, M.obs.raw);
    await A.waitForFunction(() => window.__statusTouched, null, { timeout: 1000 }).catch(() => {});
  }
  const obs = await observe(A);
  if (!obs.statusError || !/^The link's scene could not be read/.test(obs.status)) fail("broken-link", `${what}: #status should start "The link's scene could not be read", is ${short(obs.status)}`);
  const now = await storageNow(A);
  if (!isDeepStrictEqual(now, before)) fail("broken-link", `${what}: storage was written: ${short(before)} → ${short(now)}`);
  checkAll(A, obs, what);
}

/** Set a file on #import and wait until the page has dealt with it. */
async function importFile(name, text) {
  const path = join(dir, name);
  writeFileSync(path, text);
  await A.evaluate(() => (window.__statusTouched = false));
  const raw = M.obs.raw;
  await A.setInputFiles("#import", path);
  await A.waitForFunction((raw) => window.__statusTouched || JSON.stringify(window.inbetween.store.scene) !== raw, raw, { timeout: 5000 }).catch(() => {});
  return observe(A);
}

/**
 * A document whose duration the core accepts (1e-6–1e9 s) but the Duration field cannot show
 * (0.1–3600 s), its key times scaled with it; and the document the page must open instead,
 * clamped to the field's range as the page's withDuration scales (the last key time exact).
 */
function outOfRange(doc) {
  const a = doc.animation;
  const d0 = a.duration;
  const d = pick([1e8, 5e4, 3600.5, 0.05, 1e-5]);
  const want = Math.min(Math.max(d, 0.1), 3600);
  const scale = (kt, from, to) => {
    const out = kt.map((t) => (t * to) / from);
    out[out.length - 1] = to;
    return out;
  };
  const given = { ...doc, animation: { ...a, duration: d, ...(a.keyTimes ? { keyTimes: scale(a.keyTimes, d0, d) } : {}) } };
  const expected = { ...given, animation: { ...given.animation, duration: want, ...(a.keyTimes ? { keyTimes: scale(given.animation.keyTimes, d, want) } : {}) } };
  return { given, expected, want };
}

async function importValid() {
  const fromLinks = M.links.filter((l) => !isDeepStrictEqual(l.doc, M.cur.doc));
  const useLink = fromLinks.length && chance(0.4);
  let doc = useLink ? pick(fromLinks).doc : randomDoc();
  const range = !useLink && chance(0.15) ? outOfRange(doc) : null;
  if (range) doc = range.given;
  const text = chance(0.5) ? JSON.stringify(doc, null, 2) : JSON.stringify(doc);
  const what = `import a valid file (${useLink ? "a shared scene" : "generated"}, ${doc.animation.path.kind}, ` +
    `${range ? `duration ${doc.animation.duration}, ` : ""}${Buffer.byteLength(text)} bytes)`;
  act(what);
  const obs = await importFile("scene.json", text);
  if (range) {
    const rule = new RegExp(`duration: .* s is outside the Duration field's 0\\.1–3600 s; set to ${range.want} s`);
    if (!rule.test(obs.status)) fail("import-range", `${what}: #status should say the duration was set to ${range.want} s, says ${short(obs.status)}`);
    if (Number(obs.duration) !== range.want) fail("duration-field", `${what}: the Duration field shows ${short(obs.duration)}`);
  }
  finishEdit(obs, what, "change", (o) => (useLink ? diff(o.doc, doc) : subset(range?.expected ?? doc, o.doc)));
}

async function importBroken() {
  const [why, text] = pick(brokenFiles());
  const what = `import a broken file (${why})`;
  act(what);
  const before = await storageNow(A);
  const obs = await importFile("broken.json", text);
  if (!obs.statusError || !obs.status) fail("import", `${what}: no error in #status (${short(obs.status)})`);
  if (!isDeepStrictEqual(await storageNow(A), before)) fail("import", `${what}: storage was written`);
  finishEdit(obs, what, "same");
}

async function importLarge() {
  const kind = pick((process.env.MODEL_BIG ?? "padded,scene,pretty-over,near").split(","));
  let text;
  let doc = null;
  if (kind === "padded") {
    // A small valid document padded with white space past 256 KB.
    text = JSON.stringify(randomDoc()) + " ".repeat(LIMIT + 100 + int(20000));
  } else if (kind === "scene") {
    doc = manyKeysDoc(keysFor(LIMIT + 1000 + int(30000)));
    text = JSON.stringify(doc, null, 2);
  } else if (kind === "pretty-over") {
    // Under 256 KB as compact text, over it as the page exports it (pretty-printed).
    doc = manyKeysDoc(keysFor(LIMIT + 1000 + int(4000)));
    text = JSON.stringify(doc);
  } else {
    doc = nearLimitDoc(200 + int(1300));
    text = JSON.stringify(doc, null, 2);
  }
  const what = `import a large file (${kind}, ${Buffer.byteLength(text)} bytes, ${doc ? pretty(doc) : "-"} bytes as exported)`;
  act(what);
  const before = await storageNow(A);
  const obs = await importFile("large.json", text);
  if (kind === "near") {
    finishEdit(obs, what, "change", (o) => subset(doc, o.doc));
    // Keys added until the page refuses one at the limit (each is checked against the band).
    for (let k = 0; k < 30; k++) {
      const before = M.obs.raw;
      await edits.add();
      if (M.obs.raw === before) break; // refused, with its message (checked by finishEdit)
    }
    return;
  }
  if (!obs.statusError || !/256 KB/.test(obs.status)) fail("import-size", `${what}: should be refused with a message naming 256 KB, #status ${short(obs.status)}`);
  if (!isDeepStrictEqual(await storageNow(A), before)) fail("import-size", `${what}: storage was written`);
  finishEdit(obs, what, "same");
}

async function reset() {
  if (isDeepStrictEqual(M.cur.doc, M.defaultDoc)) return edits.add();
  const quick = fast();
  const what = `reset${quick ? " (in page)" : ""}`;
  act(what);
  if (!quick) await A.click("#reset", FORCE);
  const obs = await observe(A, quick ? { click: "#reset" } : null);
  finishEdit(obs, what, "change", (o) => diff(o.doc, M.defaultDoc));
}

async function storageFull() {
  const what = "storage full (setItem throws QuotaExceededError)";
  act(what);
  await A.evaluate(() => window.__modelSetItem("model.full", "1"));
  M.full = true;
  const obs = await observe(A);
  checkAll(A, obs, what);
}

async function storageFree() {
  const wait = M.unsaved && chance(0.15);
  const what = `storage free again${wait ? ", wait for the 5 s retry" : ", then an edit"}`;
  act(what);
  await A.evaluate(() => localStorage.removeItem("model.full"));
  M.full = false;
  const hadFailed = M.unsaved;
  if (wait) {
    await A.waitForFunction(() => localStorage.getItem("inbetween.scene") !== null && document.getElementById("save-state")?.textContent.trim() === "saved", null, { timeout: 7000 }).catch(() => {});
    const obs = await observe(A);
    M.saved = { doc: M.cur.doc };
    M.unsaved = false;
    M.stale = false;
    resolveOwed();
    if (!/Saved again\./.test(obs.status)) fail("saved-again", `${what}: #status should say "Saved again.", says ${short(obs.status)}`);
    checkAll(A, obs, what);
    return;
  }
  await edits.nudge();
  if (hadFailed && !/Saved again\./.test(M.obs.status)) fail("saved-again", `${what}: #status should say "Saved again.", says ${short(M.obs.status)}`);
}

async function recover() {
  const r = M.recovery;
  const same = r.valid && isDeepStrictEqual(JSON.parse(r.text), M.cur.doc);
  if (same || chance(0.15)) {
    const what = "dismiss the recoverable scene";
    act(what);
    await A.click("#recover-dismiss", FORCE);
    M.recovery = null;
    // Forgotten, as asked: Recovers undone past no longer refill the slot when redone and undone.
    for (const e of M.redo) delete e.recovered;
    M.owed = [];
    const obs = await observe(A);
    checkAll(A, obs, what);
    return;
  }
  const what = `recover (${r.reason}, ${r.valid ? "a valid scene" : "unreadable text"})`;
  act(what);
  if (r.valid) {
    await A.click("#recover", FORCE);
    const obs = await observe(A);
    M.recovery = null; // saved (storage has room), so the slot is emptied; Undo puts it back
    finishEdit(obs, what, "change", (o) => diff(o.doc, JSON.parse(r.text)));
    M.cur.recovered = { text: r.text, reason: r.reason, seq: ++M.recoverSeq };
    return;
  }
  const [download] = await Promise.all([A.waitForEvent("download", { timeout: 4000 }), A.click("#recover", FORCE)]).catch((e) => [null, e]);
  if (!download) fail("recover-download", `${what}: no download was offered`);
  else {
    if (download.suggestedFilename() !== "inbetween-recovered.json") fail("recover-download", `${what}: the download is named ${download.suggestedFilename()}`);
    const chunks = [];
    for await (const c of await download.createReadStream()) chunks.push(c);
    if (Buffer.concat(chunks).toString("utf8") !== r.text) fail("recover-download", `${what}: the download is not the recovered text`);
  }
  const obs = await observe(A);
  checkAll(A, obs, what);
}

async function corrupt() {
  const text = pick(garbage(M.savedText));
  const what = `the saved entry becomes unreadable (${short(text)}), reload`;
  act(what);
  await A.evaluate((t) => window.__modelSetItem("inbetween.scene", t), text);
  M.saved = { text, invalid: true };
  await A.reload();
  await ready(A);
  const obs = await observe(A);
  loaded(obs, what);
  checkAll(A, obs, what);
}

/** Another tab in the same browser: it opens the saved scene (or a link) and edits. */
async function tab() {
  const kind = pick(["plain", "plain", "link", "broken"]);
  const l = kind === "link" ? freshLink() : null;
  if (kind === "link" && !l) return share();
  const [why, data] = kind === "broken" ? pick(brokenLinks()) : [null, l?.data];
  const what = `another tab: ${kind === "plain" ? "opens the page and nudges a key" : kind === "link" ? "opens a shared link" : `opens a broken link (${why})`}`;
  act(what);
  const before = await storageNow(A);
  const B = await newTab(context, env.url + (data ? `#scene=${data}` : ""));
  try {
    let obs = await observe(B);
    if (obs.hash.startsWith("#scene=")) fail("hash", `${what}: the other tab's address keeps the link`);
    if (B.errors.length) fail("pageerror", `${what}: the other tab: ${B.errors.join(" | ")}`);
    if (kind === "plain") {
      const d = diff(obs.doc, loadDoc());
      if (d) fail("tab", `${what}: the other tab does not show the saved scene: ${d}`);
      const raw0 = obs.raw;
      await selectKey(B, 0);
      await B.keyboard.press("ArrowDown");
      obs = await observe(B);
      if (obs.raw === raw0) fail("tab", `${what}: the nudge in the other tab did nothing`);
      const ds = diff(JSON.parse(await storageNow(B).then((x) => x[0])), obs.doc);
      if (ds) fail("saved", `${what}: the other tab's edit was not autosaved: ${ds}`);
      M.saved = { doc: obs.doc };
    } else if (kind === "link") {
      const prev = loadDoc(); // the scene the other tab had before the link
      const d = diff(obs.doc, l.doc);
      if (d) fail("tab", `${what}: the other tab does not show the link's scene: ${d}`);
      if (obs.undoDisabled) fail("link-undo", `${what}: the link is not undoable in the other tab (Undo disabled)`);
      if (M.savedText !== null) {
        M.recovery = { text: M.savedText, reason: "link", valid: true };
        M.recoverStale = true; // tab A need not notice the slot until it loads again
      }
      M.saved = { doc: l.doc };
      if (chance(0.5)) {
        await B.click("#undo", FORCE);
        obs = await observe(B);
        const du = diff(obs.doc, prev);
        if (du) fail("link-undo", `${what}: one Undo in the other tab does not bring back the scene before the link: ${du}`);
        M.saved = { doc: obs.doc };
      }
    } else {
      if (!obs.statusError || !/^The link's scene could not be read/.test(obs.status)) fail("broken-link", `${what}: #status should start "The link's scene could not be read", is ${short(obs.status)}`);
      const d = diff(obs.doc, loadDoc());
      if (d) fail("broken-link", `${what}: the other tab does not show the saved scene: ${d}`);
      if (!isDeepStrictEqual(await storageNow(B), before)) fail("broken-link", `${what}: storage was written`);
    }
  } finally {
    await B.close();
  }
  M.stale = !isDeepStrictEqual(savedDoc(), M.cur.doc);
  const obs = await observe(A);
  checkAll(A, obs, what);
}

// ---------------------------------------------------------------- the walk

const EDITS = ["nudge", "drag", "add", "delete", "kind", "closed", "duration", "ease", "timing", "key", "retime", "tension"];
/** [name, weight, run, allowed()] */
const ACTIONS = [
  ["nudge", 9, edits.nudge],
  ["drag", 3, edits.drag],
  ["add", 8, edits.add],
  ["delete", 6, edits.delete],
  ["kind", 4, edits.kind],
  ["closed", 3, edits.closed],
  ["duration", 3, edits.duration],
  ["ease", 2, edits.ease],
  ["timing", 3, edits.timing],
  ["key", 1.5, edits.key],
  ["retime", 1.5, edits.retime],
  ["tension", 1, edits.tension],
  ["undo", 12, undo],
  ["redo", 7, redo],
  ["reload", 2.5, reload],
  ["share", 4, share],
  ["link", 3, link, () => !M.full && !M.saved?.invalid],
  ["badlink", 2, badLink, () => !M.full && !M.saved?.invalid],
  ["import", 2.5, importValid],
  ["badimport", 1.5, importBroken],
  ["bigimport", 0.6, importLarge, () => M.obs.size < LIMIT / 2],
  ["reset", 1.5, reset],
  ["full", 1.2, storageFull, () => !M.full],
  ["free", 12, storageFree, () => M.full],
  ["recover", 4, recover, () => M.recovery !== null && !M.full && !M.recoverStale],
  ["corrupt", 0.5, corrupt, () => !M.full],
  ["tab", 0.8, tab, () => !M.full && !M.saved?.invalid],
];

function chooseAction() {
  const wanted = (name) => name === "free" || ((!ONLY || ONLY.has(name) || (ONLY.has("edit") && EDITS.includes(name))) && !NOT.has(name));
  const ok = ACTIONS.filter(([name, , , allowed]) => wanted(name) && (!allowed || allowed()));
  const total = ok.reduce((s, a) => s + a[1], 0);
  let r = rng() * total;
  for (const a of ok) if ((r -= a[1]) < 0) return a;
  return ok.at(-1) ?? ACTIONS[0];
}

test(`model: ${STEPS} steps of edits, history, reloads, links, imports, full storage and recovery (seed ${SEED})`, { timeout: 60 * 60 * 1000 }, async () => {
  const t0 = Date.now();
  context = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  await context.addInitScript(quotaSwitch);
  A = await newTab(context, env.url);
  const counts = {};
  try {
    step = 0;
    act("open the page (no saved scene)");
    const obs = await observe(A);
    M.defaultDoc = obs.doc;
    M.cur = { raw: obs.raw, doc: obs.doc };
    checkAll(A, obs, "first load");
    for (step = 1; step <= STEPS; step++) {
      const [name, , run] = chooseAction();
      const ta = Date.now();
      await run();
      const c = (counts[name] ??= { n: 0, ms: 0 });
      c.n++;
      c.ms += Date.now() - ta;
      if (VERBOSE) console.log(`   ${Date.now() - ta} ms`);
      if (step % 500 === 0) await shot(A, `model-step-${step}`);
    }
  } catch (e) {
    const seconds = ((Date.now() - t0) / 1000).toFixed(0);
    await shot(A, "model-failure").catch(() => {});
    const message = [
      `model failed at step ${step} of ${STEPS} after ${seconds} s (MODEL_SEED=${SEED}):`,
      `  ${e instanceof ModelFailure ? e.message : e.stack}`,
      `replay: MODEL_SEED=${SEED} MODEL_STEPS=${step} node --test --test-concurrency=1 tests/js/model.test.mjs`,
      "last actions:",
      ...log.slice(-20).map((l) => `  ${l}`),
    ].join("\n");
    throw new Error(message);
  } finally {
    await context.close();
  }
  const per = Object.entries(counts).map(([k, c]) => `${k} ${c.n}× ${Math.round(c.ms / c.n)} ms`).join(", ");
  console.log(`model: ${STEPS} steps in ${((Date.now() - t0) / 1000).toFixed(0)} s, seed ${SEED}; ${per}`);
});
