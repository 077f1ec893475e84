// Keeping work: autosave to localStorage, files in and out, share links in the URL hash, and
// a recovery slot for whatever something other than the person's own edit displaced.
// Everything read from outside is parsed defensively and validated by the core before it
// replaces the current scene; nothing is written that the page could not read back.
import { toDocument, fromDocument } from "./scene.js";

export const STORAGE_KEY = "inbetween.scene";
export const RECOVERY_KEY = "inbetween.recovery";
/**
 * The one size limit: a scene document as the page exports it (pretty-printed JSON, UTF-8),
 * the largest form the page writes. Autosave and links hold the same document compact.
 */
export const MAX_SCENE_BYTES = 256 * 1024;
const HASH_PREFIX = "#scene=";
const KB = (bytes) => `${Math.ceil(bytes / 1024)} KB`;

const encoder = new TextEncoder();
export const byteLength = (text) => encoder.encode(text).length;

/** The canonical text of a scene: what autosave and share links hold. */
export const canonicalText = (scene) => JSON.stringify(toDocument(scene));

/** The exported file's text: the canonical document, pretty-printed. */
export function sceneText(scene) {
  return JSON.stringify(toDocument(scene), null, 2);
}

/** Null when `text` fits the limit, else the reason it does not. */
export function tooLarge(text) {
  const n = byteLength(text);
  return n > MAX_SCENE_BYTES ? `larger than ${KB(MAX_SCENE_BYTES)} (${KB(n)})` : null;
}

/** Null when the scene's exported document fits the limit, else the reason it does not. */
export const sceneTooLarge = (scene) => tooLarge(sceneText(scene));

/** Parse a document's text into a scene, or throw an Error that says why not. */
export function parseScene(text, validate) {
  if (typeof text !== "string") throw new Error("scene: must be text");
  const long = text.length > MAX_SCENE_BYTES && tooLarge(text);
  if (long) throw new Error(`scene: ${long}`);
  let doc;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    throw new Error(`scene: not JSON (${e.message})`);
  }
  const scene = fromDocument(doc, validate);
  const big = sceneTooLarge(scene);
  if (big) throw new Error(`scene: ${big} as exported`);
  return scene;
}

function read(key) {
  try {
    return localStorage.getItem(key);
  } catch {
    return null; // storage disabled: nothing saved to read
  }
}

function write(key, text) {
  try {
    localStorage.setItem(key, text);
    return true;
  } catch {
    return false; // full or disabled
  }
}

/** The saved scene's text, or null when there is none. */
export const savedText = () => read(STORAGE_KEY);

/**
 * The saved scene, null when there is none. Throws when the saved entry is broken; the
 * error's `text` is the entry, for the recovery slot.
 */
export function load(validate) {
  const text = savedText();
  if (text === null) return null;
  try {
    return parseScene(text, validate);
  } catch (e) {
    e.text = text;
    throw e;
  }
}

/** Keep `text` where the person can get it back: `reason` is "unreadable", "link", "tour" or
 *  "other tab" (a scene another tab saved, about to be overwritten by this one's); `at`,
 *  when it was first kept. False when storage refused it. */
export function keepForRecovery(text, reason, at = new Date().toISOString()) {
  return write(RECOVERY_KEY, JSON.stringify({ text, reason, at }));
}

/** The recovery slot `{ text, reason, at }`, or null. */
export function recovery() {
  const raw = read(RECOVERY_KEY);
  if (raw === null) return null;
  try {
    const r = JSON.parse(raw);
    if (r && typeof r.text === "string") return r;
  } catch {
    // an entry this page did not write: offer it as it is
  }
  return { text: raw, reason: "unreadable", at: "" };
}

export function clearRecovery() {
  try {
    localStorage.removeItem(RECOVERY_KEY);
  } catch {
    // nothing to clear
  }
}

/**
 * Autosave with retries: `save(text)` writes at once; when the write fails (storage full or
 * disabled) it keeps the text and tries again every `retryMs` and on the next save, telling
 * `onState(saved, recovered)` after every try (`recovered`: the first success after failures).
 */
export class Autosave {
  /** `known` is the saved text this page has seen (read at load, or written since). */
  constructor(onState = () => {}, { retryMs = 5000, known = savedText() } = {}) {
    this.onState = onState;
    /** Called with the reason when a text is put in the recovery slot. */
    this.onRecovery = () => {};
    this.retryMs = retryMs;
    this.known = known;
    /** A saved text to keep for Recover before it is overwritten: `{ text, reason }`. */
    this.guard = null;
    this.pending = null;
    this.timer = null;
    this.saved = true;
    this.failed = false;
  }

  /**
   * Keep the saved entry `text` in the recovery slot (for `reason`) before any save replaces
   * it: until the slot takes it, saves fail (and are retried) and the entry stays as it is.
   */
  protect(text, reason) {
    if (this.guard?.text !== text) this.guard = { text, reason };
  }

  save(text) {
    this.pending = text;
    this.flush();
  }

  /** Write the pending text; a retry (`retry`) that fails again tells no one. */
  flush(retry = false) {
    if (this.pending === null) return;
    // What would be lost by this write is kept first: the guarded text, or another tab's save
    // this page never saw. While the recovery slot refuses it, nothing is overwritten.
    const current = savedText();
    let ok = true;
    if (current !== null && current !== this.pending) {
      const reason = current === this.guard?.text ? this.guard.reason : current !== this.known ? "other tab" : null;
      if (reason) {
        ok = keepForRecovery(current, reason);
        if (ok) {
          this.guard = null;
          this.onRecovery(reason);
        }
      }
    }
    ok &&= write(STORAGE_KEY, this.pending);
    if (ok) {
      this.known = this.pending;
      this.pending = null;
      clearInterval(this.timer);
      this.timer = null;
    } else {
      this.timer ??= setInterval(() => this.flush(true), this.retryMs);
    }
    const recovered = ok && this.failed;
    this.failed = !ok;
    this.saved = ok;
    if (ok || !retry) this.onState(ok, recovered);
  }
}

function toBase64Url(text) {
  const bytes = encoder.encode(text);
  let bin = "";
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64Url(s) {
  const bin = atob(s.replace(/-/g, "+").replace(/_/g, "/"));
  return new TextDecoder("utf-8", { fatal: true }).decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

/** The share link of a scene: this page with the scene in the hash. */
export function shareUrl(scene, base = location.href) {
  const url = new URL(base);
  url.hash = HASH_PREFIX.slice(1) + toBase64Url(canonicalText(scene));
  return url.href;
}

/** Whether a URL hash carries a scene. */
export const hasScene = (hash) => hash.startsWith(HASH_PREFIX);

/** The scene in a URL hash, null when there is none; throws when it is broken. */
export function sceneFromHash(hash, validate) {
  if (!hasScene(hash)) return null;
  const data = hash.slice(HASH_PREFIX.length);
  if (data.length > (MAX_SCENE_BYTES * 4) / 3 + 4) throw new Error(`share link: larger than ${KB(MAX_SCENE_BYTES)} of scene`);
  let text;
  try {
    text = fromBase64Url(data);
  } catch {
    throw new Error("share link: not a scene link (its text is not base64url of UTF-8)");
  }
  return parseScene(text, validate);
}

/** Offer `text` as a file download. */
export function download(name, text, type = "application/json") {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
