// Keeping work: autosave to localStorage, files in and out, share links in the URL hash.
// Everything read from outside is parsed defensively and validated by the core before it
// replaces the current scene.
import { toDocument, fromDocument } from "./scene.js";

export const STORAGE_KEY = "inbetween.scene";
export const MAX_FILE_BYTES = 256 * 1024;
const HASH_PREFIX = "#scene=";

/** Parse a document's text into a scene, or throw an Error that says why not. */
export function parseScene(text, validate) {
  if (text.length > MAX_FILE_BYTES) throw new Error(`scene: larger than ${MAX_FILE_BYTES / 1024} KB`);
  let doc;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    throw new Error(`scene: not JSON (${e.message})`);
  }
  return fromDocument(doc, validate);
}

export function sceneText(scene) {
  return JSON.stringify(toDocument(scene), null, 2);
}

export function save(scene) {
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify(toDocument(scene)));
    return true;
  } catch {
    return false; // storage full or disabled: the scene stays in memory
  }
}

/** The saved scene, null when there is none; throws when the saved entry is broken. */
export function load(validate) {
  let text = null;
  try {
    text = localStorage.getItem(STORAGE_KEY);
  } catch {
    return null;
  }
  return text === null ? null : parseScene(text, validate);
}

function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = "";
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64Url(s) {
  const bin = atob(s.replace(/-/g, "+").replace(/_/g, "/"));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

/** The share link of a scene: this page with the scene in the hash. */
export function shareUrl(scene, base = location.href) {
  const url = new URL(base);
  url.hash = HASH_PREFIX.slice(1) + toBase64Url(JSON.stringify(toDocument(scene)));
  return url.href;
}

/** The scene in a URL hash, null when there is none; throws when it is broken. */
export function sceneFromHash(hash, validate) {
  if (!hash.startsWith(HASH_PREFIX)) return null;
  let text;
  try {
    text = fromBase64Url(hash.slice(HASH_PREFIX.length));
  } catch {
    throw new Error("share link: the scene is not valid base64");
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
