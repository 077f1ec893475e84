// The npm package `inbetween`: `node scripts/package.mjs` (after ./scripts/build.sh) writes
// dist/ and packs it with `npm pack` into target/npm/inbetween-<version>.tgz (not published).
//
// dist/
//   package.json   exports: "inbetween" (the library) and "inbetween/player" (the element)
//   node.js        the library in Node: the wasm read from the package, no fetch
//   index.js       the library in a browser from plain files: the wasm fetched beside it
//   bundled.js     the library through a bundler (the "browser" condition): the wasm inlined
//                  (base64), so no bundler needs an asset rule for it
//   player.browser.js  <inbetween-player> for bundlers: bundled.js, then the element
//   js/            <inbetween-player> as plain files (player.js, embed.js and what they import)
//   embed.html     the player for an <iframe>, where a task's attempt links lead
//   scenes/, exercises/  example scenes, and three exercises with their solutions
//   bin/grade.mjs  `inbetween-grade <tasks/> <submissions/>`: grade a folder of attempts
//   pkg/           the wasm-bindgen package (inbetween.js, inbetween_bg.wasm, types)
//   player.d.ts    the element's types
//
// Every file of www/ is copied as it is. One wasm instance serves a page: index.js and the
// players share js/core.js's loading; bundled.js instantiates the module before any player
// asks (player.browser.js imports it first), so core.js finds it ready.
import { execFileSync } from "node:child_process";
import { cpSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const www = join(root, "www");
const dist = join(root, "dist");
const out = join(root, "target", "npm");
const version = /^version = "([^"]+)"/m.exec(readFileSync(join(root, "Cargo.toml"), "utf8"))[1];

if (!existsSync(join(www, "pkg", "inbetween_bg.wasm"))) throw new Error("package.mjs: www/pkg is missing: run ./scripts/build.sh first");

/** The relative modules `file` imports, statically or by `import("./…")`, recursively. */
function closure(file, seen = new Set()) {
  if (seen.has(file)) return seen;
  seen.add(file);
  const text = readFileSync(file, "utf8");
  for (const m of text.matchAll(/(?:^import[^"']*|\bimport\()\s*["'](\.{1,2}\/[^"']+)["']/gm)) {
    closure(join(dirname(file), m[1]), seen);
  }
  return seen;
}

rmSync(dist, { recursive: true, force: true });
mkdirSync(dist, { recursive: true });
cpSync(join(www, "pkg"), join(dist, "pkg"), { recursive: true });
const player = join(www, "js", "player.js");
const roots = [player, join(www, "js", "embed.js")];
const modules = new Set(roots.flatMap((r) => [...closure(r)]).filter((f) => f.startsWith(join(www, "js"))));
for (const f of modules) cpSync(f, join(dist, relative(www, f)));
// embed.html (the iframe form, and where a task's "Link to this attempt" leads), the example
// scenes and the exercises with their solutions.
for (const f of ["embed.html", "embed.css", "scenes", "exercises"]) cpSync(join(www, f), join(dist, f), { recursive: true });
// The grading command, on the package's own Node entry.
mkdirSync(join(dist, "bin"));
cpSync(join(root, "bin", "grade.mjs"), join(dist, "bin", "grade.mjs"));
writeFileSync(join(dist, "bin", "library.mjs"), `// The library for the command-line tools: the package's Node entry.\nexport * from "../node.js";\n`);

const wasm = readFileSync(join(www, "pkg", "inbetween_bg.wasm"));
writeFileSync(
  join(dist, "pkg", "inbetween_bg.wasm.js"),
  `// inbetween_bg.wasm as base64, for bundlers (see bundled.js).\nexport default ${JSON.stringify(wasm.toString("base64"))};\n`,
);

const header = (what) => `// inbetween ${version}: ${what}\n`;
writeFileSync(
  join(dist, "node.js"),
  header("the library in Node. The wasm is read from the package, with no fetch.") +
    `import { readFileSync } from "node:fs";
import { initSync } from "./pkg/inbetween.js";

initSync({ module: readFileSync(new URL("./pkg/inbetween_bg.wasm", import.meta.url)) });
export * from "./pkg/inbetween.js";
`,
);
writeFileSync(
  join(dist, "index.js"),
  header("the library in a browser, as plain files: the wasm is fetched from pkg/ beside this file,") +
    `// once for the page: the players load it through the same js/core.js.
import { loadCore } from "./js/core.js";

await loadCore();
export * from "./pkg/inbetween.js";
`,
);
writeFileSync(
  join(dist, "bundled.js"),
  header("the library through a bundler. The wasm is inlined, so no asset rule is needed.") +
    `import init from "./pkg/inbetween.js";
import wasm from "./pkg/inbetween_bg.wasm.js";

await init({ module_or_path: Uint8Array.from(atob(wasm), (c) => c.charCodeAt(0)) });
export * from "./pkg/inbetween.js";
`,
);

writeFileSync(
  join(dist, "player.browser.js"),
  header("<inbetween-player> through a bundler: the library's inlined wasm first, then the element.") +
    `import "./bundled.js";

await import("./js/player.js");
`,
);

writeFileSync(
  join(dist, "player.d.ts"),
  `/** <inbetween-player scene="scene.json" controls="play,scrub,kind">: registered on import
 * (await customElements.whenDefined("inbetween-player") before calling its methods). */
export declare class InbetweenPlayer extends HTMLElement {
  /** Show a scene document ({ format: "inbetween-scene", version, animation, task? }). */
  load(doc: unknown): Promise<void>;
  /** Play from the time shown (a run of loop "once" that has ended starts again). */
  play(): void;
  pause(): void;
  /** Go to time t, in seconds within [0, 1e9]. */
  seek(t: number): void;
  readonly playing: boolean;
  readonly time: number;
  addEventListener(type: "play" | "pause", listener: (e: Event) => void, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: "timeupdate", listener: (e: CustomEvent<{ time: number }>) => void, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: "change", listener: (e: CustomEvent<{ scene: unknown }>) => void, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
}
declare global {
  interface HTMLElementTagNameMap {
    "inbetween-player": InbetweenPlayer;
  }
}
`,
);

const types = "./pkg/inbetween.d.ts";
const pkg = {
  name: "inbetween",
  version,
  description: "Keyframe interpolation, splines, arc length and speed control, compiled to WebAssembly; and <inbetween-player> for course pages",
  license: "MIT OR Apache-2.0",
  type: "module",
  sideEffects: ["./js/player.js", "./js/player-element.js", "./player.browser.js", "./index.js", "./bundled.js", "./node.js"],
  exports: {
    ".": { types, node: "./node.js", browser: "./bundled.js", default: "./index.js" },
    "./player": { types: "./player.d.ts", browser: "./player.browser.js", default: "./js/player.js" },
    "./package.json": "./package.json",
  },
  types,
  bin: { "inbetween-grade": "./bin/grade.mjs" },
  files: ["*.js", "*.d.ts", "js/", "pkg/", "bin/", "scenes/", "exercises/", "embed.html", "embed.css", "README.md"],
  engines: { node: ">=20" },
};
writeFileSync(join(dist, "package.json"), JSON.stringify(pkg, null, 2) + "\n");
writeFileSync(
  join(dist, "README.md"),
  `# inbetween ${version}

Keyframe interpolation (linear, Hermite, Bézier, B-spline, Catmull-Rom, natural splines),
arc length, speed control and easing, compiled to WebAssembly; and \`<inbetween-player>\`,
an animated scene for a course page.

\`\`\`js
import { Curve } from "inbetween";          // Node, or a bundler: ready on import
const c = new Curve({ kind: "catmull-rom", points: [[0, 0], [100, 50], [200, 0]] });
c.pointAt(0.5);                              // Float64Array [x, y]
\`\`\`

\`\`\`html
<script type="module" src="node_modules/inbetween/js/player.js"></script>
<inbetween-player scene="scene.json" controls="play,scrub"></inbetween-player>
\`\`\`

The whole API, its accuracy and its limits: the project's README.
`,
);

mkdirSync(out, { recursive: true });
const packed = execFileSync("npm", ["pack", "--pack-destination", out, "--silent"], { cwd: dist, encoding: "utf8" }).trim().split("\n").pop();
console.log(join(relative(root, out), packed));
