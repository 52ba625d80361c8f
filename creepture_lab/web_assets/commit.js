// Creepture Lab's page script: typed values are applied whole, and open sections stay open.
//
// viser's number boxes send every keystroke. The lab puts each setting in a form of its
// own and applies it only when the form is submitted: Enter does that (the browser's
// implicit submission); this script also submits when the box loses focus or a slider is
// released. Mantine's own blur handler is kept from running: it would clamp an out-of-range
// number to the range and send that, a value nobody typed.
(() => {
  if (window.__creeptureCommit) return;
  window.__creeptureCommit = true;

  const formOf = (el) => (el instanceof Element ? el.closest("form") : null);
  const submit = (form) => {
    if (form && form.isConnected) form.requestSubmit();
  };

  window.addEventListener(
    "focusout",
    (event) => {
      const input = event.target;
      if (!(input instanceof HTMLInputElement) || input.type === "checkbox") return;
      const form = formOf(input);
      if (!form) return;
      event.stopPropagation();
      submit(form);
    },
    true,
  );

  // A slider is released where the pointer is let go, which may be outside it.
  let sliding = null;
  window.addEventListener(
    "pointerdown",
    (event) => {
      const slider = event.target instanceof Element ? event.target.closest(".mantine-Slider-root") : null;
      sliding = slider ? formOf(slider) : null;
    },
    true,
  );
  window.addEventListener(
    "pointerup",
    () => {
      const form = sliding;
      sliding = null;
      // after the slider's own handler has sent its last value
      if (form) setTimeout(() => submit(form), 0);
    },
    true,
  );
  const STEP_KEYS = ["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "Home", "End", "PageUp", "PageDown"];
  window.addEventListener(
    "keyup",
    (event) => {
      const el = event.target;
      if (!STEP_KEYS.includes(event.key) || !(el instanceof Element)) return;
      if (el.closest(".mantine-Slider-root")) submit(formOf(el));
    },
    true,
  );

  // <details data-keep="NAME"> keep their open state across redraws and reloads.
  const KEY = "creepture-lab:open:";
  document.addEventListener(
    "toggle",
    (event) => {
      const el = event.target;
      if (el instanceof HTMLDetailsElement && el.dataset.keep)
        localStorage.setItem(KEY + el.dataset.keep, el.open ? "1" : "0");
    },
    true,
  );
  const restore = (root) => {
    for (const el of root.querySelectorAll("details[data-keep]")) {
      const kept = localStorage.getItem(KEY + el.dataset.keep);
      if (kept !== null && el.open !== (kept === "1")) el.open = kept === "1";
    }
  };
  new MutationObserver((records) => {
    for (const r of records)
      for (const node of r.addedNodes) if (node instanceof Element) restore(node.parentElement || node);
  }).observe(document.body, { childList: true, subtree: true });
  restore(document);
})();
