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
// The glue is wasm-bindgen's, at the version Cargo.lock pins (=0.2.130): each pattern must
// match as many times as expected, or the build fails here rather than ship an unguarded
// method.
import { readFileSync, writeFileSync } from "node:fs";

const file = process.argv[2];
let js = readFileSync(file, "utf8");

const GUARD = `
/** The pointer of \`self\`, a live \`C\`, or an Error naming \`this\`. */
function __wbgLive(self, C, name) {
    const ptr = self instanceof C ? self.__wbg_ptr : 0;
    if (!ptr) throw new Error(\`this: must be \${/^[AEIOU]/.test(name) ? "an" : "a"} \${name} that has not been freed\`);
    return ptr;
}
`;

const classes = [...js.matchAll(/^export class (\w+) \{$/gm)].map((m) => ({ name: m[1], at: m.index }));
if (classes.length === 0) throw new Error("glue.mjs: no exported class found");
let out = "";
let last = 0;
for (let i = 0; i < classes.length; i++) {
  const { name, at } = classes[i];
  const end = i + 1 < classes.length ? classes[i + 1].at : js.length;
  let body = js.slice(at, end);
  const calls = (body.match(/wasm\.\w+\(this\.__wbg_ptr\b/g) ?? []).length;
  body = body.replace(/wasm\.(\w+)\(this\.__wbg_ptr\b/g, `wasm.$1(__wbgLive(this, ${name}, "${name}")`);
  const free = /( *)free\(\) \{\n\s*const ptr = this\.__destroy_into_raw\(\);/;
  if (calls === 0 || !free.test(body)) throw new Error(`glue.mjs: the glue of class ${name} is not as expected`);
  body = body.replace(
    free,
    (m, indent) =>
      `${indent}free() {\n${indent}    if (!(this instanceof ${name})) throw new Error("this: must be ${/^[AEIOU]/.test(name) ? "an" : "a"} ${name}");\n` +
      `${indent}    if (!this.__wbg_ptr) return;\n${indent}    const ptr = this.__destroy_into_raw();`,
  );
  out += js.slice(last, at) + body;
  last = end;
}
out += js.slice(last);
if (/wasm\.\w+\(this\.__wbg_ptr\b/.test(out)) throw new Error("glue.mjs: a method outside a class passes this.__wbg_ptr");
// After the imports.
const imports = [...out.matchAll(/^import .*;$/gm)];
const after = imports.length ? imports[imports.length - 1].index + imports[imports.length - 1][0].length : 0;
out = out.slice(0, after) + "\n" + GUARD + out.slice(after);
writeFileSync(file, out);
