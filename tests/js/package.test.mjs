// The npm package (scripts/package.mjs), installed from its packed tarball into fresh
// projects, used the three ways the README gives: (a) in Node, (b) through a bundler
// (esbuild, offline), (c) as plain files copied next to a page. Each is a project of its
// own in a temp folder that knows nothing of this repository but the tarball.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync, mkdirSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { serve } from "../../scripts/serve.mjs";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
const SCENE = readFileSync(join(ROOT, "www", "scenes", "loop.json"), "utf8");
const KEYS = [[0, 0], [100, 50], [200, 0], [300, 80]];
let tarball;
let work;

/** A fresh project in its own folder, with the packed tarball installed (offline). */
function project(name) {
  const dir = join(work, name);
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, "package.json"), JSON.stringify({ name: `try-${name}`, private: true, type: "module" }));
  execFileSync("npm", ["install", "--offline", "--no-audit", "--no-fund", "--silent", tarball], { cwd: dir, stdio: "pipe" });
  return dir;
}

/** Open `dir` served on loopback in headless Chromium: `{ page, requests, errors, close }`. */
async function browse(dir, path) {
  const server = await serve(0, "127.0.0.1", dir);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  });
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  const requests = [];
  const errors = [];
  page.on("request", (r) => requests.push(new URL(r.url()).pathname));
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  await page.goto(server.url + path);
  return { page, requests, errors, close: async () => (await browser.close(), await server.close()) };
}

/** What the page's module script and its player report, once the player has drawn. */
async function report(page) {
  await page.waitForFunction(() => window.result && document.querySelector("inbetween-player")?.state, null, { timeout: 20_000 });
  return page.evaluate(() => ({ result: window.result, state: document.querySelector("inbetween-player").state, error: document.querySelector("inbetween-player").shadowRoot.querySelector(".error").textContent }));
}

before(() => {
  const out = execFileSync(process.execPath, [join(ROOT, "scripts", "package.mjs")], { cwd: ROOT, encoding: "utf8" });
  tarball = join(ROOT, out.trim().split("\n").pop());
  work = mkdtempSync(join(tmpdir(), "inbetween-package-"));
});
after(() => rmSync(work, { recursive: true, force: true }));

test("the tarball holds the library, the player, the wasm and the types, and nothing else", () => {
  const files = execFileSync("tar", ["tzf", tarball], { encoding: "utf8" }).trim().split("\n").map((f) => f.replace(/^package\//, "")).sort();
  for (const f of ["package.json", "README.md", "node.js", "index.js", "bundled.js", "player.d.ts", "js/player.js", "js/player-element.js", "js/core.js", "pkg/inbetween.js", "pkg/inbetween_bg.wasm", "pkg/inbetween.d.ts"]) {
    assert.ok(files.includes(f), `${f} is in the package`);
  }
  assert.deepEqual(files.filter((f) => !/^(js\/\w[\w-]*\.js|pkg\/.*|bin\/\w+\.mjs|scenes\/[\w-]+\.json|exercises\/(solutions\/)?[\w-]+\.json|embed\.(html|css)|[\w.]+\.(js|d\.ts|json|md))$/.test(f)), [], "no stray files");
  const pkg = JSON.parse(execFileSync("tar", ["xzf", tarball, "-O", "package/package.json"], { encoding: "utf8" }));
  assert.equal(pkg.name, "inbetween");
  assert.equal(pkg.version, /^version = "([^"]+)"/m.exec(readFileSync(join(ROOT, "Cargo.toml"), "utf8"))[1], "the crate's version");
});

test("(a) in Node: import { Curve } from \"inbetween\" answers at once, with no fetch", () => {
  const dir = project("node");
  writeFileSync(join(dir, "a.mjs"), `
    globalThis.fetch = () => { throw new Error("fetched"); };
    const { Curve, Animation, easeNames } = await import("inbetween");
    const c = new Curve({ kind: "catmull-rom", points: ${JSON.stringify(KEYS)} });
    const a = new Animation({ path: { kind: "linear", points: [[0, 0], [10, 0]] }, duration: 2 });
    console.log(JSON.stringify({ end: [...c.pointAt(1)], length: c.length(), mid: [...a.positionAt(1)], eases: easeNames().length }));
  `);
  const r = JSON.parse(execFileSync(process.execPath, ["a.mjs"], { cwd: dir, encoding: "utf8" }));
  assert.deepEqual(r.end, KEYS.at(-1));
  assert.ok(r.length > 300 && r.length < 400, `length ${r.length}`);
  assert.deepEqual(r.mid, [5, 0]);
  assert.ok(r.eases > 10);
  // The types are where package.json says.
  const pkg = JSON.parse(readFileSync(join(dir, "node_modules", "inbetween", "package.json"), "utf8"));
  const types = readFileSync(join(dir, "node_modules", "inbetween", pkg.exports["."].types), "utf8");
  assert.match(types, /export class Curve/);
  assert.match(readFileSync(join(dir, "node_modules", "inbetween", pkg.exports["./player"].types), "utf8"), /"inbetween-player": InbetweenPlayer/);
  // The grading command, through npm's link, on the package's own exercises and solutions.
  const ex = join(dir, "node_modules", "inbetween", "exercises");
  const out = execFileSync(join(dir, "node_modules", ".bin", "inbetween-grade"), [ex, join(ex, "solutions"), "--csv", join(dir, "g.csv")], { cwd: dir, encoding: "utf8" });
  assert.match(out, /^3 of 3 pass; written /m);
  assert.equal(readFileSync(join(dir, "g.csv"), "utf8").trim().split("\n").length, 4);
});

test("(b) through a bundler (esbuild): one file each, library and player, no wasm to serve", async () => {
  const dir = project("bundler");
  writeFileSync(join(dir, "main.js"), `
    import { Curve } from "inbetween";
    import "inbetween/player";
    const c = new Curve({ kind: "catmull-rom", points: ${JSON.stringify(KEYS)} });
    window.result = { end: [...c.pointAt(1)] };
  `);
  const esbuild = join(ROOT, "node_modules", ".bin", "esbuild");
  execFileSync(esbuild, ["main.js", "--bundle", "--format=esm", "--platform=browser", "--outfile=site/main.js", "--log-level=warning"], { cwd: dir, stdio: "pipe" });
  const bundle = readFileSync(join(dir, "site", "main.js"), "utf8");
  assert.equal(bundle.split("AGFzbQ").length - 1, 1, "one copy of the wasm (base64 of \\0asm) in the bundle");
  writeFileSync(join(dir, "site", "loop.json"), SCENE);
  writeFileSync(join(dir, "site", "index.html"), `<!doctype html><link rel="icon" href="data:,"><script type="module" src="main.js"></script><inbetween-player scene="loop.json"></inbetween-player>`);
  const b = await browse(join(dir, "site"), "index.html");
  try {
    const r = await report(b.page);
    assert.deepEqual(r.result.end, KEYS.at(-1));
    assert.ok(Number.isFinite(r.state.x) && Number.isFinite(r.state.y), "the player placed its object");
    assert.equal(r.error, "");
    assert.deepEqual(b.errors, []);
    assert.deepEqual(b.requests.filter((p) => !["/index.html", "/main.js", "/loop.json"].includes(p)), [], "nothing but the bundle and the scene");
  } finally {
    await b.close();
  }
});

test("(c) as plain files copied next to a page: one <script type=module>, the wasm fetched beside", async () => {
  const dir = project("plain");
  const site = join(dir, "site");
  cpSync(join(dir, "node_modules", "inbetween"), join(site, "inbetween"), { recursive: true });
  writeFileSync(join(site, "loop.json"), SCENE);
  writeFileSync(join(site, "page.js"), `import { Curve } from "./inbetween/index.js";\nwindow.result = { end: [...new Curve({ kind: "linear", points: [[0, 0], [4, 2]] }).pointAt(1)] };\n`);
  writeFileSync(join(site, "index.html"), `<!doctype html><link rel="icon" href="data:,"><script type="module" src="inbetween/js/player.js"></script><script type="module" src="page.js"></script><inbetween-player scene="loop.json" controls="play,scrub"></inbetween-player>`);
  const b = await browse(site, "index.html");
  try {
    const r = await report(b.page);
    assert.deepEqual(r.result.end, [4, 2]);
    assert.ok(Number.isFinite(r.state.x) && Number.isFinite(r.state.y), "the player placed its object");
    assert.equal(r.error, "");
    assert.deepEqual(b.errors, []);
    assert.equal(b.requests.filter((p) => p.endsWith(".wasm")).length, 1, "the wasm fetched once, for the library and the player");
    assert.ok(!b.requests.some((p) => p.includes("bundled") || p.includes("base64")), "no inlined copy is loaded");
  } finally {
    await b.close();
  }
  assert.ok(existsSync(join(site, "inbetween", "pkg", "inbetween_bg.wasm")));
});
