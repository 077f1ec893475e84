// The crate's import graph: every `use crate::…`, `crate::…` path and `super::` of src/
// (outside `#[cfg(test)]` items) must point down the layers below, and no modules may
// import each other in a circle. Node, no dependencies; exits 1 on a violation.
//
//   node scripts/layers.mjs              check src/ (runs the self-test first)
//   node scripts/layers.mjs --graph      print every edge as well
//
// A module's layer is that of its first path segment (`geom::segment` is in geom). Within
// one layer imports may go either way, as long as they make no circle. A parent module that
// declares or re-exports its own children (`kinds/mod.rs` → `kinds::linear`) does not
// depend on them, so that edge is not counted; a child's `super::` is.
import { readFileSync, readdirSync, statSync, mkdtempSync, mkdirSync, writeFileSync, rmSync } from "node:fs";
import { join, relative, dirname } from "node:path";
import { tmpdir } from "node:os";
import { fileURLToPath } from "node:url";

/** Lowest first: a module may import from its own layer or any earlier one. */
export const LAYERS = [
  ["geom"],
  ["kinds"],
  ["curve", "arclen", "subdivision"],
  ["ease", "rotation", "track", "spring", "animation", "motion", "task"],
  ["spec"],
  ["export"],
  ["wasm"],
];
/** Modules that import nothing of the crate, usable from any layer: number formatting
 * (`export::number`, for the spec's messages as for the exports). Checked to stay leaves. */
export const LEAVES = ["export::number"];

const rank = new Map(LAYERS.flatMap((names, i) => names.map((n) => [n, i])));

/** The text with comments, strings and chars blanked (braces in them would mislead). */
function code(text) {
  return text
    .replace(/\/\*[\s\S]*?\*\//g, " ")
    .replace(/r(#*)"[\s\S]*?"\1/g, '""')
    .replace(/"(?:\\[\s\S]|[^"\\])*"/g, '""')
    .replace(/'(?:\\.|[^\\'\n])'/g, "' '")
    .replace(/\/\/.*$/gm, "");
}

/** The text without `#[cfg(test)]` items (a `mod tests { … }`, a `fn`, a `use …;`). */
function withoutTests(text) {
  let out = "";
  let i = 0;
  const re = /#\[cfg\(test\)\]/g;
  for (let m; (m = re.exec(text)); ) {
    out += text.slice(i, m.index);
    let j = m.index + m[0].length;
    while (j < text.length && text[j] !== ";" && text[j] !== "{") j++;
    if (text[j] === "{") {
      for (let depth = 0; j < text.length; j++) {
        if (text[j] === "{") depth++;
        else if (text[j] === "}" && --depth === 0) break;
      }
    }
    i = j + 1;
    re.lastIndex = i;
  }
  return out + text.slice(i);
}

/** Every .rs file below `src`, as [module path, file]: `geom::segment`, `kinds` (mod.rs). */
function modules(src) {
  const out = [];
  const walk = (dir) => {
    for (const name of readdirSync(dir).sort()) {
      const file = join(dir, name);
      if (statSync(file).isDirectory()) walk(file);
      else if (name.endsWith(".rs")) {
        const parts = relative(src, file).replace(/\.rs$/, "").split(/[\\/]/);
        if (parts.at(-1) === "mod") parts.pop();
        if (parts.length === 1 && (parts[0] === "lib" || parts[0] === "main")) continue;
        out.push([parts.join("::"), file]);
      }
    }
  };
  walk(src);
  return out;
}

/** The `crate::…` paths a file's code names, `use` groups expanded one level
 * (`crate::geom::{basis::Basis, segment}` → `geom::basis::Basis`, `geom::segment`). */
function paths(text, self) {
  const out = [];
  const expand = (prefix, body) => {
    // Split the group at top-level commas.
    let depth = 0, start = 0;
    const items = [];
    for (let k = 0; k <= body.length; k++) {
      const c = body[k];
      if (c === "{") depth++;
      else if (c === "}") depth--;
      else if ((c === "," && depth === 0) || k === body.length) {
        items.push(body.slice(start, k).trim());
        start = k + 1;
      }
    }
    for (const item of items) {
      if (!item) continue;
      const g = item.match(/^([\w:]*?)::\{([\s\S]*)\}$/);
      if (g) expand(`${prefix}::${g[1]}`, g[2]);
      else out.push(`${prefix}::${item.split(/\s+as\s+/)[0]}`.replace(/::self$/, ""));
    }
  };
  for (const m of text.matchAll(/\b(crate|super)::\{([^;]*)\}/g)) expand(m[1], m[2]);
  for (const m of text.matchAll(/\b(crate|super)((?:::\w+)+)/g)) out.push(m[1] + m[2]);
  return [...new Set(out)].map((p) => {
    if (!p.startsWith("super")) return p.replace(/^crate::/, "");
    // `super` of `a::b` (a file `a/b.rs`) is `a`.
    const up = self.split("::").slice(0, -1);
    return [...up, ...p.split("::").slice(1)].join("::");
  });
}

/** The module a path lands in: its longest prefix that is a module. */
function resolve(path, known) {
  const parts = path.split("::").filter(Boolean);
  for (let n = parts.length; n > 0; n--) {
    const m = parts.slice(0, n).join("::");
    if (known.has(m)) return m;
  }
  return null;
}

const top = (m) => m.split("::")[0];
const layerOf = (m) => (LEAVES.includes(m) ? -1 : rank.get(top(m)));

/** The edges and the problems of the tree at `src`. */
export function check(src) {
  const mods = modules(src);
  const known = new Set(mods.map(([m]) => m));
  const problems = [];
  const edges = new Map(mods.map(([m]) => [m, new Set()]));
  for (const [m, file] of mods) {
    if (layerOf(m) === undefined) problems.push(`${m}: in no layer (add it to LAYERS in scripts/layers.mjs)`);
    const text = withoutTests(code(readFileSync(file, "utf8")));
    for (const p of paths(text, m)) {
      const to = resolve(p, known);
      // Itself, or a parent naming its own child (a `mod`/`pub use` of it).
      if (!to || to === m || to.startsWith(`${m}::`)) continue;
      edges.get(m).add(to);
      if (LEAVES.includes(m)) problems.push(`${m}: a leaf, yet imports ${to}`);
      else if (layerOf(to) > layerOf(m)) {
        problems.push(`${m} (layer ${top(m)}) imports ${to} (layer ${top(to)}), which is above it`);
      }
    }
  }
  // Circles: a depth-first search for a back edge.
  const state = new Map();
  const stack = [];
  const visit = (m) => {
    state.set(m, 1);
    stack.push(m);
    for (const to of edges.get(m) ?? []) {
      if (state.get(to) === 1) problems.push(`a circle: ${[...stack.slice(stack.indexOf(to)), to].join(" → ")}`);
      else if (!state.has(to)) visit(to);
    }
    stack.pop();
    state.set(m, 2);
  };
  for (const [m] of mods) if (!state.has(m)) visit(m);
  return { edges, problems };
}

/** The checker on small trees: a clean one passes, an upward import and a circle fail. */
export function selfTest() {
  const dir = mkdtempSync(join(tmpdir(), "layers-"));
  const tree = (files) => {
    rmSync(dir, { recursive: true, force: true });
    for (const [f, text] of Object.entries(files)) {
      mkdirSync(dirname(join(dir, f)), { recursive: true });
      writeFileSync(join(dir, f), text);
    }
    return check(dir).problems;
  };
  const base = {
    "lib.rs": "mod geom; mod curve; mod spec;",
    "geom/mod.rs": "pub mod segment;\npub use segment::Segment;",
    "geom/segment.rs": "pub struct Segment;",
    "curve.rs": 'use crate::geom::{segment::Segment, Segment as S};\n// use crate::spec::X;\nconst A: &str = "crate::spec::X";\n#[cfg(test)]\nmod tests { use crate::spec::X; }',
    "spec/mod.rs": "use crate::curve::Curve; fn f() { crate::geom::Segment; }",
  };
  const failures = [];
  const expect = (name, problems, pattern) => {
    const ok = pattern ? problems.some((p) => pattern.test(p)) : problems.length === 0;
    if (!ok) failures.push(`${name}: got ${JSON.stringify(problems)}`);
  };
  try {
    expect("a clean tree", tree(base), null);
    expect("an upward use", tree({ ...base, "geom/segment.rs": "use crate::curve::Curve;" }), /geom::segment .*imports curve/);
    expect("an upward path in code", tree({ ...base, "curve.rs": "fn f() { crate::spec::read(); }" }), /curve .*imports spec/);
    expect("an upward use in a group", tree({ ...base, "curve.rs": "use crate::{geom::Segment, spec::X};" }), /curve .*imports spec/);
    expect("a circle", tree({ ...base, "geom/mod.rs": "pub mod segment; pub mod cubic;", "geom/cubic.rs": "use super::segment::Segment;", "geom/segment.rs": "use crate::geom::cubic::C;" }), /circle/);
    expect("a module in no layer", tree({ ...base, "extra.rs": "" }), /in no layer/);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return failures;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const failures = selfTest();
  if (failures.length) {
    console.error(`layers: the self-test failed:\n  ${failures.join("\n  ")}`);
    process.exit(1);
  }
  const src = join(dirname(fileURLToPath(import.meta.url)), "..", "src");
  const { edges, problems } = check(src);
  if (process.argv.includes("--graph")) {
    for (const [m, to] of edges) if (to.size) console.log(`${m} → ${[...to].sort().join(", ")}`);
  }
  if (problems.length) {
    console.error(`layers: ${problems.length} problem(s):\n  ${problems.join("\n  ")}`);
    process.exit(1);
  }
  const n = [...edges.values()].reduce((a, s) => a + s.size, 0);
  console.log(`layers: ${edges.size} modules, ${n} imports, all pointing down (${LAYERS.map((l) => l.join(" ")).join(" ← ")})`);
}
