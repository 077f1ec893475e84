// The page's work in headless Chromium: the time from navigation to the first drawn frame
// (median of 5 loads), and the work per frame while a key of a 10-, 100- and 1,000-key
// curve is dragged (median and p95 over 60 frames), and while a key of the graph editor is
// dragged with 5 tracks of 200 keys each in the scene. `node bench/interaction.mjs` after
// ./scripts/build.sh; writes bench/interaction.json.
import { writeFileSync } from "node:fs";
import { open, freshPage, dragCost, graphDragCost } from "../tests/js/browser.mjs";

const env = await open();
try {
  const loads = [];
  for (let i = 0; i < 5; i++) {
    const p = await freshPage(env);
    loads.push(await p.evaluate(() => window.inbetween.firstFrameMs));
    await p.context().close();
  }
  loads.sort((a, b) => a - b);
  const p = await freshPage(env);
  const drags = {};
  for (const n of [10, 100, 1000]) {
    const { median, p95, frames } = await dragCost(p, n);
    drags[n] = { median, p95, frames };
  }
  await p.context().close();
  const q = await freshPage(env);
  const { median, p95, frames } = await graphDragCost(q, 5, 200);
  await q.context().close();
  const result = { firstFrameMs: loads[2], drags, graph: { tracks: 5, keys: 200, median, p95, frames } };
  console.log(`navigation to first drawn frame: ${result.firstFrameMs.toFixed(0)} ms (median of 5 loads)`);
  console.log("| keys | median ms/frame | p95 ms/frame |\n| ---: | ---: | ---: |");
  for (const [n, d] of Object.entries(drags)) console.log(`| ${n} | ${d.median.toFixed(2)} | ${d.p95.toFixed(2)} |`);
  const g = result.graph;
  console.log(`graph editor, a key of one of ${g.tracks} tracks of ${g.keys} keys dragged: median ${g.median.toFixed(2)}, p95 ${g.p95.toFixed(2)} ms/frame`);
  writeFileSync(new URL("./interaction.json", import.meta.url), JSON.stringify(result, null, 2));
} finally {
  await env.close();
}
