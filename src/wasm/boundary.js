// The JS side of the binding: every JS value a caller passes in that is more than a number,
// a boolean or a string is read here, in JS, before wasm allocates anything for it.
//
// Getters, Proxy traps and array holes run user code. They run only in this module, while
// nothing holds a view of wasm memory, and whatever they throw is caught and reported; what
// they return is copied, each value read once in a pass, into arrays this module owns
// (fresh, or its own tape), which Rust then copies into wasm memory in one go. A reader
// returns what it read, or an error message without the argument's name (`[3]: must be a
// finite number, got NaN`, `: must be …`), which Rust prefixes with the name.
//
// Nothing here calls a method a caller could have replaced on the value itself: the kind
// and length of a typed array come from the intrinsic getters of %TypedArray%.prototype.

const typedPrototype = Object.getPrototypeOf(Uint8Array.prototype);
const typedNameOf = Object.getOwnPropertyDescriptor(typedPrototype, Symbol.toStringTag).get;
const typedLengthOf = Object.getOwnPropertyDescriptor(typedPrototype, "length").get;

/** A typed array's name (`Float32Array`), or undefined for anything else; runs no user code. */
function typedName(v) {
  return typedNameOf.call(v);
}

/** Whether `name` is the name of a typed array of numbers (not of bigints). */
function ofNumbers(name) {
  return name !== undefined && name[0] !== "B";
}

/** What `v` is, for messages: its typeof, or `null`, `array`, `Float32Array`, `DataView`. */
export function typeName(v) {
  if (v === null) return "null";
  const type = typeof v;
  if (type !== "object") return type;
  const typed = typedName(v);
  if (typed !== undefined) return typed;
  if (ArrayBuffer.isView(v)) return "DataView";
  try {
    if (Array.isArray(v)) return "array";
  } catch {
    // A revoked Proxy.
  }
  return "object";
}

/** `v` if it is a number, else NaN: the readers' fast path (a NaN is then looked at again). */
export function num(v) {
  return typeof v === "number" ? v : NaN;
}

/** What a getter or trap threw, shortly. */
function thrown(e) {
  try {
    if (e instanceof Error) return String(e).slice(0, 200);
  } catch {
    // Its toString threw too.
  }
  return `a thrown ${typeName(e)}`;
}

/** Whether `len` (as an array or a Proxy gave it) is an array length. */
function isLength(len) {
  return typeof len === "number" && Number.isInteger(len) && len >= 0 && len <= 4294967295;
}

/**
 * `v`, an array or a typed array of at most `max` finite numbers, copied into a fresh
 * Float64Array: its length is read once, checked against `max` before anything is copied,
 * and each item read once. Or the error, unnamed.
 */
export function readNumbers(v, max) {
  let len, i = 0;
  try {
    const typed = typedName(v);
    if (ofNumbers(typed)) len = typedLengthOf.call(v); // 0 once its buffer is detached
    else if (typed === undefined && Array.isArray(v)) len = v.length; // once: a getter may change it
    else return `: must be an array or typed array of numbers, got ${typeName(v)}`;
    if (!isLength(len)) return `: must have a whole number length, got ${typeName(len)}`;
    if (len > max) return `: must have at most ${max} numbers, got ${len}`;
    const out = new Float64Array(len);
    if (typed) out.set(v);
    for (; i < len; i++) {
      const x = typed ? out[i] : v[i];
      if (typeof x !== "number") return `[${i}]: must be a number, got ${typeName(x)}`;
      if (x - x !== 0) return `[${i}]: must be a finite number, got ${x}`;
      out[i] = x;
    }
    return out;
  } catch (e) {
    return `${len === undefined ? "" : `[${i}]`}: could not be read: ${thrown(e)}`;
  }
}

// A spec as plain data for the core, in two crossings: a Float64Array "tape" of tags and
// numbers, and its strings (keys, names) joined into one, each on the tape as its length in
// UTF-16 units:
//   0 null or undefined · 1 false · 2 true · 3 number, x · 4 string, its length ·
//   5 array of numbers, n, x₁ … xₙ · 6 other array, n, items · 7 object, n, (key, value)s ·
//   8 anything else, a description (its length) ·
//   9 array of arrays of m ≥ 1 numbers each (points), n, m, the n·m numbers ·
//   10 a value nested too deeply · 11 a value beyond the budget.
// An array is tried as numbers, then as points, then item by item, each pass reading what it
// writes, so the tape is whole whatever a getter does between passes.

/** The most numbers on the tape: 2^24, 128 MiB (as a curve's points, 5.6 million in 3D). */
const MAX_NUMBERS = 1 << 24;
/** The most UTF-16 units of all strings together, and of any one string. */
const MAX_TEXT = 1 << 23;
const MAX_STRING = 1024;
/** The deepest nesting read. */
const MAX_DEPTH = 64;
// Arrays and objects walked before the rest reads as too large: shared sub-arrays (or a
// value that contains itself) could otherwise make the walk exponential. Arrays of points
// count once; 100,000 points that are not all arrays of numbers take 100,001 of it, and a
// track of 100,000 keys with free handles 300,001 (each key, its `in` and its `out`).
const BUDGET = 1 << 20;

const TOO_MANY = { message: `: too large to read: more than ${MAX_NUMBERS} numbers` };
const TOO_LONG = { message: `: too large to read: more than ${MAX_TEXT} characters of names and keys` };

/** The length of `v` if it is an array or a typed array of numbers, else -1. */
function listLength(v) {
  if (typeof v !== "object" || v === null) return -1;
  const typed = typedName(v);
  if (typed !== undefined) return ofNumbers(typed) ? typedLengthOf.call(v) : -1;
  if (!Array.isArray(v)) return -1;
  const len = v.length;
  return isLength(len) ? len : -1;
}

let text = "";

/**
 * `value` as plain data: the tape (a Float64Array) or, when it cannot be read, the error,
 * unnamed; `encodedText()` then gives its strings, joined. Each call has a tape of its own,
 * so a getter may build a Curve while its spec is read.
 */
export function encode(value) {
  let tape = new Float64Array(1024);
  let n = 0;
  let units = 0;
  let budget = BUDGET;
  const parts = [];

  /** Room for `k` more numbers on the tape, or the whole spec is too large. */
  function room(k) {
    if (n + k <= tape.length) return;
    if (n + k > MAX_NUMBERS) throw TOO_MANY;
    const grown = new Float64Array(Math.min(MAX_NUMBERS, Math.max(2 * tape.length, n + k)));
    grown.set(tape.subarray(0, n));
    tape = grown;
  }

  /** A string's length onto the tape (room made by the caller), the string into the text,
   *  its lone surrogates made U+FFFD first (one unit each): joined, a lone half at the end
   *  of one string and one at the start of the next would read as a pair. */
  function str(s) {
    units += s.length;
    if (units > MAX_TEXT) throw TOO_LONG;
    parts.push(s.toWellFormed());
    tape[n++] = s.length;
  }

  function other(what) {
    tape[n++] = 8;
    str(what);
  }

  function walk(v, depth) {
    room(2);
    const type = typeof v;
    if (type === "number") {
      tape[n++] = 3;
      tape[n++] = v;
    } else if (v === null || v === undefined) tape[n++] = 0;
    else if (type === "boolean") tape[n++] = v ? 2 : 1;
    else if (type === "string") {
      if (v.length > MAX_STRING) other(`a string of ${v.length} characters`);
      else {
        tape[n++] = 4;
        str(v);
      }
    } else if (type !== "object") other(type);
    else if (depth > MAX_DEPTH) tape[n++] = 10;
    else if (--budget < 0) tape[n++] = 11;
    else {
      const typed = typedName(v);
      if (ofNumbers(typed)) {
        const len = typedLengthOf.call(v);
        room(2 + len);
        tape[n++] = 5;
        tape[n++] = len;
        tape.set(v, n);
        n += len;
      } else if (typed !== undefined) array(v, depth, typedLengthOf.call(v)); // of bigints
      else if (Array.isArray(v)) array(v, depth, v.length);
      else object(v, depth);
    }
  }

  /** The array (or bigint typed array) `v` of length `len`, as read once. */
  function array(v, depth, len) {
    if (!isLength(len)) return other("an array whose length is not a whole number");
    const start = n;
    // All numbers?
    room(2 + len);
    tape[n++] = 5;
    tape[n++] = len;
    let i = 0, first;
    for (; i < len; i++) {
      const x = v[i];
      if (typeof x !== "number") {
        first = x;
        break;
      }
      tape[n++] = x;
    }
    if (i === len) return;
    // Points: every item a list of the first one's m ≥ 1 numbers.
    const m = i === 0 ? listLength(first) : -1;
    if (m > 0) {
      n = start;
      room(3);
      tape[n++] = 9;
      tape[n++] = len;
      tape[n++] = m;
      let k = 0;
      rows: for (; k < len; k++) {
        const row = k === 0 ? first : v[k];
        if (listLength(row) !== m) break;
        room(m);
        if (typedName(row) !== undefined) {
          tape.set(row, n);
          n += m;
          continue;
        }
        for (let j = 0; j < m; j++) {
          const x = row[j];
          if (typeof x !== "number") break rows;
          tape[n++] = x;
        }
      }
      if (k === len) return;
    }
    // Anything else, item by item (the numbers before `first` as read).
    const head = tape.slice(start + 2, start + 2 + i);
    n = start;
    tape[n++] = 6;
    tape[n++] = len;
    for (let k = 0; k < len; k++) walk(k < i ? head[k] : k === i ? first : v[k], depth + 1);
  }

  function object(v, depth) {
    const keys = Object.keys(v);
    const count = keys.length;
    for (let k = 0; k < count; k++) {
      if (keys[k].length > MAX_STRING) return other(`an object with a key of ${keys[k].length} characters`);
    }
    tape[n++] = 7;
    tape[n++] = count;
    for (let k = 0; k < count; k++) {
      room(1);
      str(keys[k]);
      walk(v[keys[k]], depth + 1);
    }
  }

  try {
    walk(value, 0);
    text = parts.join("");
    return tape.subarray(0, n);
  } catch (e) {
    text = "";
    return e === TOO_MANY || e === TOO_LONG ? e.message : `: could not be read: ${thrown(e)}`;
  }
}

export function encodedText() {
  return text;
}

/**
 * `Curve.continuity()`'s objects from 5 numbers per joint (joint, position, first, second,
 * class), the class an index into `names` (space-separated).
 */
export function joints(numbers, names) {
  const classes = names.split(" ");
  const out = new Array(numbers.length / 5);
  for (let k = 0, i = 0; i < numbers.length; k++, i += 5) {
    out[k] = {
      joint: numbers[i],
      position: numbers[i + 1],
      first: numbers[i + 2],
      second: numbers[i + 3],
      class: classes[numbers[i + 4]],
    };
  }
  return out;
}
