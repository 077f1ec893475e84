// The Export menu: each format a file made by the core's exporters from the scene on the
// stage, with a one-line note of what it holds. The page writes no format itself.

/** The SVG file of a curve: its path data (letters, spaces and numbers, from the core), in
 *  the board's box, or the curve's own (with a margin) where it leaves the board or is tiny
 *  on it (the box of its Bézier points, which hold it). */
function svg(curve) {
  const b = curve.toBezier();
  const d = curve.dim;
  const xs = b.filter((_, i) => i % d === 0), ys = b.filter((_, i) => i % d === 1);
  const [x0, y0, x1, y1] = [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
  let box = [0, 0, 960, 600];
  // Beyond the board, or a tenth of it (a scene in 0..1 units): the curve's own box.
  if (x0 < 0 || y0 < 0 || x1 > 960 || y1 > 600 || Math.max(x1 - x0, y1 - y0) < 60) {
    const m = 0.05 * Math.max(x1 - x0, y1 - y0) || 1;
    box = [x0 - m, y0 - m, x1 - x0 + 2 * m, y1 - y0 + 2 * m];
  }
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${box.join(" ")}">\n` +
    `  <path d="${curve.toSvgPath()}" fill="none" stroke="#2458d6" stroke-width="3"/>\n</svg>\n`;
}

/** A module of `element.animate(keyframes, options)`'s arguments (JSON has no Infinity). */
function webAnimation({ keyframes, options }) {
  const { iterations, ...rest } = options;
  const count = Number.isFinite(iterations) ? String(iterations) : "Infinity";
  return "// The scene as Web Animations: element.animate(keyframes, options).\n" +
    `export const keyframes = ${JSON.stringify(keyframes, null, 1)};\n` +
    `export const options = { ...${JSON.stringify(rest)}, iterations: ${count} };\n`;
}

/** The formats, in menu order: `make({ scene, curve, animation, sceneText })` gives the text. */
export const FORMATS = [
  { id: "export", label: "JSON scene", file: "scene.json", type: "application/json",
    note: "the scene itself: Import JSON opens it again",
    make: ({ scene, sceneText }) => sceneText(scene) },
  { id: "export-svg", label: "SVG path", file: "curve.svg", type: "image/svg+xml",
    note: "the curve as one path of exact cubic Béziers",
    make: ({ curve }) => svg(curve) },
  { id: "export-css", label: "CSS keyframes", file: "inbetween.css", type: "text/css",
    note: "@keyframes that move, turn and scale an element along the path",
    make: ({ animation }) => animation.toCssKeyframes("inbetween") },
  { id: "export-wa", label: "Web Animations", file: "inbetween-animation.js", type: "text/javascript",
    note: "a module of keyframes and options for element.animate()",
    make: ({ animation }) => webAnimation(animation.toWebAnimation()) },
  { id: "export-gltf", label: "glTF", file: "inbetween.gltf", type: "model/gltf+json",
    note: "a glTF 2.0 node moved, turned and scaled along the path",
    make: ({ animation }) => animation.toGltf() },
];

/**
 * The menu's rows into `list` (a button and its note each); a click downloads the format
 * made from `state()`, or reports why it cannot be made.
 */
export function exportMenu(list, state, download, report) {
  for (const f of FORMATS) {
    const row = document.createElement("li");
    const button = document.createElement("button");
    button.type = "button";
    button.id = f.id;
    button.textContent = f.label;
    const note = document.createElement("span");
    note.className = "note";
    note.textContent = f.note;
    row.append(button, note);
    list.append(row);
    button.addEventListener("click", () => {
      let text;
      try {
        text = f.make(state());
      } catch (e) {
        return report(`${f.label}: ${e.message}`);
      }
      download(f.file, text, f.type);
    });
  }
}
