// The first-run hint on the stage: what a click, a drag and a knob do. Shown until the
// person's first edit, then never again (a flag in localStorage; where storage is refused,
// until the first edit of each visit).

const FLAG = "inbetween.hinted";

export function firstRunHint(store, hint) {
  try {
    if (localStorage.getItem(FLAG) !== null) return;
  } catch {
    // No storage: show it.
  }
  hint.hidden = false;
  let shown = true;
  store.on("change", (how) => {
    if (!shown || (how !== "edit" && how !== "drag")) return;
    shown = false;
    hint.hidden = true;
    try {
      localStorage.setItem(FLAG, "1");
    } catch {
      // Full or refused: hidden for this visit.
    }
  });
}
