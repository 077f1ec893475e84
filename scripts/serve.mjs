// Serve www/ on loopback with sirv. `node scripts/serve.mjs [port]`, or import
// { serve } and call it (the e2e tests do, on a free port: 0).
import http from "node:http";
import { fileURLToPath } from "node:url";
import sirv from "sirv";

const root = fileURLToPath(new URL("../www", import.meta.url));

/** Start the server (of www/, or of `dir`); resolves to { url, close() }. */
export function serve(port = 0, host = "127.0.0.1", dir = root) {
  const handler = sirv(dir, { dev: true, etag: true });
  const server = http.createServer((req, res) =>
    handler(req, res, () => {
      res.statusCode = 404;
      res.end("not found");
    }),
  );
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(port, host, () => {
      const { port } = server.address();
      resolve({
        url: `http://${host}:${port}/`,
        close: () => new Promise((done) => server.close(done)),
      });
    });
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { url } = await serve(Number(process.argv[2] ?? 8080));
  console.log(`inbetween is served at ${url}`);
}
