// Guard the receiver of every method in wasm-bindgen's JS glue: `node scripts/glue.mjs
// www/pkg/inbetween.js` (build.sh runs it before minifying).
//
// The glue passes `this.__wbg_ptr` to wasm as it finds it. For a freed object that is 0, and
// wasm-bindgen's shim then throws from inside wasm ("null pointer passed to rust"): a throw
// that unwinds wasm frames without restoring wasm's stack pointers, so each such call leaks
// a little of the shadow stack and of the externref stack, and after about a thousand calls
// on a freed object the module traps for good. For another class's object (`Curve.prototype
// .pointAt.call(animation)`) it is that object's pointer, read as the wrong type. So each
// method here first checks, in JS, that `this` is a live object of its class, and throws an
// Error naming `this` otherwise; `free()` of a freed object does nothing.
//
// `__wbg_ptr` itself is an ordinary property anyone can write (`c.__wbg_ptr = 8`), and
// `instanceof` can be fooled (`Object.setPrototypeOf(animation, Curve.prototype)`). So the
// pointer wasm receives comes from a module-private WeakMap, set where the glue creates an
// object and deleted where it frees one, holding the class with the pointer: `__wbg_ptr` is
// left for wasm-bindgen's own bookkeeping and read by nothing that reaches wasm.
//
// The glue is wasm-bindgen's, at the version Cargo.lock pins (=0.2.130): each pattern must
// match as many times as expected, or the build fails here rather than ship an unguarded
// method.
import { readFileSync, writeFileSync } from "node:fs";

const file = process.argv[2];
let js = readFileSync(file, "utf8");

const GUARD = `
/** Each live object of the glue's classes: object → [its class, its pointer]. */
const __wbgPtrs = new WeakMap();
/** The pointer of \`self\`, a live \`C\`, or an Error naming \`this\`. */
function __wbgLive(self, C, name) {
    const entry = __wbgPtrs.get(self);
    if (entry === undefined || entry[0] !== C) throw new Error(\`this: must be \${/^[AEIOU]/.test(name) ? "an" : "a"} \${name} that has not been freed\`);
    return entry[1];
}
`;

/** "a" or "an" before `name`. */
const article = (name) => (/^[AEIOU]/.test(name) ? "an" : "a");

/** Replace `pattern` in `text` exactly `count` times, or fail the build. */
function replaceExactly(text, pattern, replacement, count, what) {
  const found = (text.match(new RegExp(pattern.source, "g")) ?? []).length;
  if (found !== count) throw new Error(`glue.mjs: ${what}: expected ${count}, found ${found}`);
  return text.replace(new RegExp(pattern.source, "g"), replacement);
}

const classes = [...js.matchAll(/^export class (\w+) \{$/gm)].map((m) => ({ name: m[1], at: m.index }));
if (classes.length === 0) throw new Error("glue.mjs: no exported class found");
// Module-level helpers that replace the glue's public `static __wrap(ptr)` (which made any
// number a live object: `Animation.__wrap(8)`) and `__destroy_into_raw()` (which dropped an
// object's registration without freeing it), so that page code can reach neither. Freeing
// writes nothing to the object, so a frozen one frees too.
let helpers = "";
let out = "";
let last = 0;
for (let i = 0; i < classes.length; i++) {
  const { name, at } = classes[i];
  const end = i + 1 < classes.length ? classes[i + 1].at : js.length;
  let body = js.slice(at, end);
  const what = `class ${name}`;
  const calls = (body.match(/wasm\.\w+\(this\.__wbg_ptr\b/g) ?? []).length;
  if (calls === 0) throw new Error(`glue.mjs: ${what} has no method`);
  body = body.replace(/wasm\.(\w+)\(this\.__wbg_ptr\b/g, `wasm.$1(__wbgLive(this, ${name}, "${name}")`);
  const wrap = new RegExp(
    `( *)static __wrap\\(ptr\\) \\{\\n\\s*const obj = Object\\.create\\(${name}\\.prototype\\);\\n\\s*obj\\.__wbg_ptr = ptr;\\n` +
      `\\s*${name}Finalization\\.register\\(obj, obj\\.__wbg_ptr, obj\\);\\n\\s*return obj;\\n\\1\\}\\n`,
  );
  if (wrap.test(body)) {
    body = body.replace(wrap, "");
    helpers += `
/** ${article(name)[0].toUpperCase() + article(name).slice(1)} ${name} for the pointer wasm returned. */
function __wbgWrap${name}(ptr) {
    const obj = Object.create(${name}.prototype);
    obj.__wbg_ptr = ptr;
    __wbgPtrs.set(obj, [${name}, ptr]);
    ${name}Finalization.register(obj, ptr, obj);
    return obj;
}
`;
  } else if (/__wrap/.test(body)) throw new Error(`glue.mjs: ${what}: __wrap is not as expected`);
  body = replaceExactly(
    body,
    new RegExp(`( *)__destroy_into_raw\\(\\) \\{\\n\\s*const ptr = this\\.__wbg_ptr;\\n\\s*this\\.__wbg_ptr = 0;\\n\\s*${name}Finalization\\.unregister\\(this\\);\\n\\s*return ptr;\\n\\1\\}\\n`),
    "",
    1,
    `${what}: __destroy_into_raw`,
  );
  helpers += `
/** The pointer of \`self\`, a live ${name}, now no longer live (its entry goes first, so
 *  nothing can reach the freed pointer; nothing is written to \`self\`). */
function __wbgDestroy${name}(self) {
    const ptr = __wbgPtrs.get(self)[1];
    __wbgPtrs.delete(self);
    ${name}Finalization.unregister(self);
    return ptr;
}
`;
  // Where the glue creates an object: its constructor.
  body = replaceExactly(
    body,
    /( *)this\.__wbg_ptr = ret\[0\];\n/,
    (m, indent) => `${m}${indent}__wbgPtrs.set(this, [${name}, this.__wbg_ptr]);\n`,
    1,
    `${what}: constructor`,
  );
  body = replaceExactly(
    body,
    /( *)free\(\) \{\n\s*const ptr = this\.__destroy_into_raw\(\);/,
    (m, indent) =>
      `${indent}free() {\n` +
      `${indent}    const entry = __wbgPtrs.get(this);\n` +
      `${indent}    if (entry === undefined ? !(this instanceof ${name}) : entry[0] !== ${name}) throw new Error("this: must be ${article(name)} ${name}");\n` +
      `${indent}    if (entry === undefined) return;\n${indent}    const ptr = __wbgDestroy${name}(this);`,
    1,
    `${what}: free`,
  );
  out += js.slice(last, at) + body;
  last = end;
}
out += js.slice(last);
for (const { name } of classes) out = out.replaceAll(`${name}.__wrap(`, `__wbgWrap${name}(`);
if (/wasm\.\w+\(this\.__wbg_ptr\b|__wrap\b|__destroy_into_raw/.test(out)) throw new Error("glue.mjs: an unguarded pointer, __wrap or __destroy_into_raw is left");
// After the imports.
const imports = [...out.matchAll(/^import .*;$/gm)];
const after = imports.length ? imports[imports.length - 1].index + imports[imports.length - 1][0].length : 0;
out = out.slice(0, after) + "\n" + GUARD + helpers + out.slice(after);
writeFileSync(file, out);
