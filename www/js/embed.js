// embed.html?controls=…&overlays=…#scene=…: one scene for an <iframe>, sized to it. Every
// attribute of <inbetween-player> is a query parameter of the same name (`?paused`,
// `?t=1.5`, `?tour-step=3`, `?theme=dark`, …); `scene` is a scene file's URL, used when the
// hash holds no scene.
// Everything but the element is imported when used: a package that cannot load is then said
// inside the player (player.js), not a module graph that never runs.
import "./player.js";

const player = document.getElementById("player");
const params = new URLSearchParams(location.search);
try {
  const [{ sceneFromHash }, { toDocument }, { loadCore }, { ATTRIBUTES }] = await Promise.all([
    import("./storage.js"), import("./scene.js"), import("./core.js"), import("./player-options.js"),
  ]);
  for (const name of ATTRIBUTES) if (name !== "scene" && params.has(name)) player.setAttribute(name, params.get(name));
  const core = await loadCore();
  let scene = null;
  try {
    scene = sceneFromHash(location.hash, (spec) => new core.Animation(spec).free());
  } catch (e) {
    player.fail("scene", `The link's scene could not be read (${e.message}).`);
  }
  if (scene) player.load(toDocument(scene));
  else if (!player.errors.scene && !params.has("tour-step")) player.setAttribute("scene", params.get("scene") ?? "scenes/loop.json");
} catch (e) {
  player.fail("start", `inbetween could not start: ${e.message}`);
}
