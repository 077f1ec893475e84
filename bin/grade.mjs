#!/usr/bin/env node
// Grade a folder of submitted scenes against a folder of exercises:
//
//   node bin/grade.mjs <tasks/> <submissions/> [--csv grades.csv]
//
// Each exercise is a scene document with a `task` (its `id` names it); each submission a
// scene document (a file the playground exported, or a player's `change` document saved)
// whose `task.id` says which exercise it answers. Every file whose name ends in .json (any
// case; links followed) is read; other files are counted and named as skipped. The teacher's task is checked, never the copy a
// submission carries, against the submission's animation, by the core (checkTask). Prints a
// table, writes the CSV (default grades.csv in the current folder), and exits 0; a file that
// cannot be read is a row that says why, not a stop.
import { readdirSync, readFileSync, realpathSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { checkTask } from "./library.mjs";

/** Whether `path` is a file (following links). */
const isFile = (path) => {
  try {
    return statSync(path).isFile();
  } catch {
    return false;
  }
};

/** The scene documents in `dir`: `[{ file, doc }]` or `[{ file, error }]`, by file name; and
 *  the names of the files skipped (not .json). */
function documents(dir) {
  const names = readdirSync(dir).filter((n) => isFile(join(dir, n))).sort();
  const skipped = names.filter((n) => !/\.json$/i.test(n));
  const docs = names
    .filter((n) => /\.json$/i.test(n))
    .map((file) => {
      try {
        const doc = JSON.parse(readFileSync(join(dir, file), "utf8").replace(/^\uFEFF/, ""));
        if (typeof doc !== "object" || doc === null || doc.format !== "inbetween-scene") throw new Error("not an inbetween scene document");
        if (doc.version !== 1) throw new Error(`version: must be 1, got ${JSON.stringify(doc.version)}`);
        return { file, doc };
      } catch (e) {
        return { file, error: e.message };
      }
    });
  return Object.assign(docs, { skipped });
}

/** One row per submission: `{ file, task, pass, passed, of, details }`. */
export function grade(tasksDir, submissionsDir) {
  const tasks = new Map();
  for (const { file, doc, error } of documents(tasksDir)) {
    if (error) throw new Error(`${join(tasksDir, file)}: ${error}`);
    if (typeof doc.task?.id !== "string") throw new Error(`${join(tasksDir, file)}: task.id: must be a string naming the exercise`);
    if (tasks.has(doc.task.id)) throw new Error(`${join(tasksDir, file)}: task.id: "${doc.task.id}" names another exercise too`);
    tasks.set(doc.task.id, doc.task);
  }
  const submissions = documents(submissionsDir);
  const rows = submissions.map(({ file, doc, error }) => {
    const id = doc?.task?.id;
    const row = { file, task: typeof id === "string" ? id : "", pass: false, passed: 0, of: 0, details: "" };
    if (error) return { ...row, details: error };
    const task = tasks.get(id);
    if (!task) {
      const why = id === undefined ? "task.id: missing (which exercise does it answer?)" : typeof id !== "string" ? "task.id: must be a string" : `no exercise "${id}" in ${tasksDir}`;
      return { ...row, details: why };
    }
    try {
      // The teacher's conditions only (its title and text are for people).
      const r = checkTask({ conditions: task.conditions }, doc.animation);
      const details = r.results.map((x, i) => `${x.pass ? "ok" : "FAIL"} ${Object.keys(task.conditions[i])[0]} ${x.class ?? Number(x.measured.toPrecision(4))}`).join("; ");
      return { ...row, pass: r.pass, passed: r.results.filter((x) => x.pass).length, of: r.results.length, details };
    } catch (e) {
      return { ...row, of: task.conditions.length, details: e.message };
    }
  });
  return Object.assign(rows, { skipped: submissions.skipped });
}

/** A CSV field: quoted where it must be, and never read as a formula by a spreadsheet. */
function csvField(v) {
  let t = String(v);
  if (/^[=+\-@\t\r]/.test(t)) t = `'${t}`;
  return /[",\n\r]/.test(t) ? `"${t.replace(/"/g, '""')}"` : t;
}
export const toCsv = (rows) => ["file,task,pass,passed,of,details", ...rows.map((r) => [r.file, r.task, r.pass, r.passed, r.of, r.details].map(csvField).join(","))].join("\n") + "\n";

// Run as a command (also through npm's `inbetween-grade` link), not when imported.
if (process.argv[1] && import.meta.url === pathToFileURL(realpathSync(process.argv[1])).href) {
  const args = process.argv.slice(2);
  const at = args.indexOf("--csv");
  const csv = at >= 0 ? args.splice(at, 2)[1] : "grades.csv";
  if (args.length !== 2 || !csv) {
    console.error("usage: node bin/grade.mjs <tasks/> <submissions/> [--csv grades.csv]");
    process.exit(2);
  }
  let rows;
  try {
    rows = grade(args[0], args[1]);
  } catch (e) {
    console.error(`grade: ${e.message}`);
    process.exit(2);
  }
  const w = Math.max(10, ...rows.map((r) => r.file.length));
  const t = Math.max(4, ...rows.map((r) => r.task.length));
  console.log(`${"submission".padEnd(w)}  ${"task".padEnd(t)}  result  details`);
  for (const r of rows) console.log(`${r.file.padEnd(w)}  ${r.task.padEnd(t)}  ${(r.pass ? "pass" : "fail").padEnd(4)} ${`${r.passed}/${r.of}`.padStart(3)}  ${r.details}`);
  try {
    writeFileSync(csv, toCsv(rows));
  } catch (e) {
    console.error(`grade: --csv ${csv}: ${e.message}`);
    process.exit(2);
  }
  const passed = rows.filter((r) => r.pass).length;
  const skipped = rows.skipped.length ? `; skipped ${rows.skipped.length} not .json: ${rows.skipped.join(", ")}` : "";
  console.log(`${passed} of ${rows.length} pass; written ${csv}${skipped}`);
}
