// embed.html#scene=…?controls=…: one scene for an <iframe>, sized to it, with the controls
// its author allows (`?controls=play,scrub,kind`; default play,scrub).
// Everything but the element is imported when used: a package that cannot load is then said
// inside the player (player.js), not a module graph that never runs.
import "./player.js";

const player = document.getElementById("player");
const params = new URLSearchParams(location.search);
if (params.has("controls")) player.setAttribute("controls", params.get("controls"));
try {
  const [{ sceneFromHash }, { toDocument }, { loadCore }] = await Promise.all([
    import("./storage.js"), import("./scene.js"), import("./core.js"),
  ]);
  const core = await loadCore();
  let scene = null;
  try {
    scene = sceneFromHash(location.hash, (spec) => new core.Animation(spec).free());
  } catch (e) {
    player.fail("scene", `The link's scene could not be read (${e.message}).`);
  }
  if (scene) player.load(toDocument(scene));
  else if (!player.errors.scene) player.setAttribute("scene", params.get("scene") ?? "scenes/loop.json");
} catch (e) {
  player.fail("start", `inbetween could not start: ${e.message}`);
}
