// Headless Chromium (the system's, via playwright-core) against www/ served on loopback.
import { chromium } from "playwright-core";
import { mkdirSync } from "node:fs";
import { serve } from "../../scripts/serve.mjs";

export const SHOTS = new URL("../../test-results/screenshots/", import.meta.url);
mkdirSync(SHOTS, { recursive: true });

const ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];

/** Start the server and the browser; `close()` stops both. */
export async function open() {
  const server = await serve(0);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ARGS,
  });
  return {
    url: server.url,
    browser,
    async close() {
      await browser.close();
      await server.close();
    },
  };
}

/**
 * A new page at `path` whose console errors and page errors are collected in `errors`.
 * Resolves once the page has drawn its first frames.
 */
export async function page(env, path = "", { width = 1280, height = 800, dpr = 1, init } = {}) {
  const context = await env.browser.newContext({ viewport: { width, height }, deviceScaleFactor: dpr });
  const p = await context.newPage();
  const errors = [];
  p.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  p.on("pageerror", (e) => errors.push(String(e)));
  if (init) await p.addInitScript(init);
  await p.goto(env.url + path);
  await p.waitForFunction(() => window.inbetween?.frames > 2);
  p.errors = errors;
  return p;
}

export function shot(p, name) {
  return p.screenshot({ path: new URL(`${name}.png`, SHOTS).pathname });
}
