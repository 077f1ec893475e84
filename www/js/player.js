// <inbetween-player>: drop it into any page with one module script tag. The element itself
// (player-element.js) imports the core's package; when that cannot load (no pkg/ beside the
// page, a server that refuses it), an element that says so takes its place, so a player is
// never a blank box. The message has the same place as the element's own errors.

try {
  await import("./player-element.js");
} catch (e) {
  if (!customElements.get("inbetween-player")) {
    const message = `inbetween could not start: ${e?.message ?? e}`;
    customElements.define("inbetween-player", class extends HTMLElement {
      connectedCallback() {
        if (this.shadowRoot) return;
        const p = document.createElement("p");
        p.className = "error";
        p.setAttribute("role", "alert");
        p.textContent = message;
        this.attachShadow({ mode: "open" }).append(p);
      }

      /** The element's own error reporting, so that a page driving it (embed.js) can too. */
      fail(_what, text) {
        const p = this.shadowRoot?.querySelector(".error");
        if (p) p.textContent = text;
      }
    });
  }
}
