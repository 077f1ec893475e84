// Exercises that check themselves: the three of www/exercises/ (constant speed, no overshoot,
// a C2 loop) against their reference solutions, the grading command over folders of them,
// and a player that shows a scene's task and checks it live as the keys are dragged.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync, cpSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import core from "./core.mjs";
import { open, shot } from "./browser.mjs";

const ROOT = fileURLToPath(new URL("../..", import.meta.url));
const EXERCISES = join(ROOT, "www", "exercises");
const SOLUTIONS = join(EXERCISES, "solutions");
const NAMES = ["c2-loop", "constant-speed", "no-overshoot"];
const read = (dir, name) => JSON.parse(readFileSync(join(dir, `${name}.json`), "utf8"));

test("each exercise's starting scene fails its task and its reference solution passes", () => {
  assert.deepEqual(readdirSync(EXERCISES).filter((f) => f.endsWith(".json")).sort(), NAMES.map((n) => `${n}.json`));
  for (const name of NAMES) {
    const [start, solution] = [read(EXERCISES, name), read(SOLUTIONS, name)];
    assert.equal(start.task.id, name);
    assert.deepEqual(solution.task, start.task, `${name}: the solution answers the same task`);
    const a = core.checkTask(start.task, start.animation);
    const b = core.checkTask(start.task, solution.animation);
    assert.equal(a.pass, false, `${name}: the start fails`);
    assert.equal(b.pass, true, `${name}: the solution passes: ${JSON.stringify(b.results)}`);
    assert.equal(a.results.length, start.task.conditions.length);
  }
});

test("checkTask: the numbers measured, and errors that name the field", () => {
  const line = { path: { kind: "linear", points: [[0, 0], [100, 0]] }, duration: 2 };
  const r = core.checkTask({ conditions: [{ passes: [50, 3], between: [0, 2], within: 5 }, { arrives: "still" }, { length: [0, 99] }] }, line);
  assert.equal(r.pass, false);
  assert.deepEqual(r.results.map((x) => x.pass), [true, false, false]);
  assert.ok(Math.abs(r.results[0].measured - 3) < 1e-12 && Math.abs(r.results[0].time - 1) < 1e-9);
  assert.ok(Math.abs(r.results[1].measured - 50) < 1e-6, "50 units/s at the end");
  assert.throws(() => core.checkTask({ conditions: [{ passes: [1, 2], between: [0, 1] }] }, line), { message: "task.conditions[0]: missing field `within`" });
  assert.throws(() => core.checkTask({ conditions: [{ length: [0, 1] }] }, { path: 5 }), { message: /^animation.path: invalid type: number 5/ });
  assert.throws(() => core.checkTask(null, line), { message: /^task: invalid type: null/ });
});

test("bin/grade.mjs grades a folder of submissions: a table, a CSV, and a row for each broken one", () => {
  const dir = mkdtempSync(join(tmpdir(), "inbetween-grade-"));
  try {
    const subs = join(dir, "submissions");
    cpSync(SOLUTIONS, subs, { recursive: true });
    cpSync(join(EXERCISES, "no-overshoot.json"), join(subs, "late.json"));
    // A student who edited the task in their copy is still graded on the teacher's.
    const cheat = read(EXERCISES, "constant-speed");
    cheat.task.conditions = [{ length: [0, 1e9] }];
    writeFileSync(join(subs, "cheat.json"), JSON.stringify(cheat));
    writeFileSync(join(subs, "broken.json"), "{ not json");
    writeFileSync(join(subs, "other.json"), JSON.stringify({ ...read(SOLUTIONS, "c2-loop"), task: { id: "nope", conditions: [] } }));
    const out = execFileSync(process.execPath, [join(ROOT, "bin", "grade.mjs"), EXERCISES, subs, "--csv", join(dir, "g.csv")], { cwd: dir, encoding: "utf8" });
    assert.match(out, /^submission\s+task\s+result\s+details$/m);
    assert.match(out, /^3 of 7 pass; written /m);
    const csv = readFileSync(join(dir, "g.csv"), "utf8").trim().split("\n");
    assert.equal(csv[0], "file,task,pass,passed,of,details");
    const rows = Object.fromEntries(csv.slice(1).map((l) => [l.split(",")[0], l]));
    for (const name of NAMES) assert.match(rows[`${name}.json`], new RegExp(`^${name}\\.json,${name},true,`));
    assert.match(rows["late.json"], /^late\.json,no-overshoot,false,2,4,FAIL overshoot 17\.78; FAIL continuity C0/);
    assert.match(rows["cheat.json"], /^cheat\.json,constant-speed,false,1,2,FAIL speed/);
    assert.match(rows["broken.json"], /^broken\.json,,false,0,0,"?.*JSON/);
    assert.match(rows["other.json"], /^other\.json,nope,false,0,0,"no exercise ""nope"" in /);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

let env;
before(async () => (env = await open()));
after(() => env?.close());

test("a player shows a scene's task, checks it as a key is dragged, and links the attempt", async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 1000, height: 1000 } });
  const p = await ctx.newPage();
  const errors = [];
  p.on("pageerror", (e) => errors.push(String(e)));
  await p.goto(env.url + "players.html");
  await p.evaluate(() => customElements.whenDefined("inbetween-player"));
  await p.evaluate(() => {
    document.querySelectorAll("inbetween-player").forEach((e) => e.remove());
    const el = document.createElement("inbetween-player");
    el.id = "x";
    el.setAttribute("scene", "exercises/no-overshoot.json");
    el.setAttribute("editable", "");
    el.setAttribute("paused", "");
    document.querySelector("main").append(el);
  });
  await p.waitForFunction(() => document.getElementById("x").taskResult);
  const panel = () => p.evaluate(() => {
    const r = document.getElementById("x").shadowRoot;
    return { title: r.querySelector(".task-title").textContent, items: [...r.querySelectorAll(".task li")].map((li) => [li.className, li.textContent]), verdict: r.querySelector(".verdict span").textContent, link: r.querySelector(".attempt").href };
  });
  const before = await panel();
  assert.equal(before.title, "No overshoot");
  assert.deepEqual(before.items.map((i) => i[0]), ["fail", "fail", "pass", "pass"]);
  assert.match(before.items[0][1], /^no stretch overshoots by more than 0\.01: overshoots by 17\.78$/);
  assert.equal(before.verdict, "2 of 4 hold.");
  // Drag the third key halfway down the step: the bulge changes, and the check with it.
  const [from, to] = await p.evaluate(() => {
    const el = document.getElementById("x");
    const r = el.shadowRoot.querySelector("canvas").getBoundingClientRect();
    const at = (k) => { const [sx, sy] = el.view.toScreen(k.x, k.y); return [r.left + sx, r.top + sy]; };
    const [a, b] = [el.scene.keys[1], el.scene.keys[2]];
    return [at(b), at({ x: b.x, y: (a.y + b.y) / 2 })];
  });
  await p.mouse.move(...from);
  await p.mouse.down();
  await p.mouse.move(...to, { steps: 5 });
  await p.mouse.up();
  const after = await panel();
  assert.notDeepEqual(after.items, before.items, "checked again after the drag");
  const moved = await p.evaluate(() => document.getElementById("x").scene.keys[2].y);
  assert.ok(Math.abs(moved - 300) < 1, `the key at y = ${moved}`);
  assert.match(after.link, /embed\.html\?editable&controls=play%2Cscrub#scene=/);
  // The link opens the attempt, with its task, in embed.html.
  const q = await ctx.newPage();
  await q.goto(after.link);
  await q.waitForFunction(() => document.getElementById("player").taskResult);
  assert.deepEqual(await q.evaluate(() => document.getElementById("player").scene.keys.map((k) => [k.x, k.y])), await p.evaluate(() => document.getElementById("x").scene.keys.map((k) => [k.x, k.y])));
  await shot(p, "player-task");
  assert.deepEqual(errors, []);
  await ctx.close();
});
