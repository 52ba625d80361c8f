// Creepture Lab's page script: typed values are applied whole, and open sections stay open.
//
// viser's number boxes send every keystroke. The lab puts each setting in a form of its
// own and applies it only when the form is submitted: Enter does that (the browser's
// implicit submission); this script also submits when the box loses focus or a slider is
// released. Mantine's own blur handler is kept from running: it would clamp an out-of-range
// number to the range and send that, a value nobody typed.
//
// A submit carries the value the box shows. viser sends a control's keystrokes through one
// throttle that keeps only the latest message waiting, and on a loaded page keystrokes were
// seen never to reach the server: the form then applied a value from halfway through the
// typing (0 for 0.1). So this script hands viser's websocket worker the box's value and then
// the submit, in that order, past the throttle; the server (lab/commit.py) registers which
// form each control sits in. Where it cannot (no message sent yet, an unregistered form), it
// falls back to viser's own submit after the control has been quiet for longer than the
// throttle.
(() => {
  if (window.__creeptureCommit) return;
  window.__creeptureCommit = true;
  const forms = (window.__creeptureForms ??= {}); // control uuid -> {form, text}

  // viser's worker, seen on its way out with any message for the server
  let socket = null;
  const post = Worker.prototype.postMessage;
  Worker.prototype.postMessage = function (data, ...rest) {
    if (data && data.type === "send") socket = this;
    return post.call(this, data, ...rest);
  };
  const send = (message) => post.call(socket, { type: "send", message });

  const QUIET_MS = 80; // more than viser's 50 ms throttle
  let lastChange = 0;
  const changed = () => {
    lastChange = performance.now();
  };
  window.addEventListener("input", changed, true);

  const formOf = (el) => (el instanceof Element ? el.closest("form") : null);
  const ours = new WeakSet(); // forms this script is submitting now
  const viserSubmit = (form) => {
    if (!form || !form.isConnected) return;
    ours.add(form);
    try {
      // an event of our own: after the browser's submission was held back, requestSubmit()
      // fired nothing (Chromium 150)
      form.dispatchEvent(new Event("submit", { bubbles: true, cancelable: true }));
    } finally {
      ours.delete(form);
    }
  };
  // What the form's box shows: text for a text box, a number (NaN if it is none) otherwise.
  const draftOf = (form, entry) => {
    const box = form.querySelector("input:not([type=checkbox]):not([type=hidden])");
    if (!box) return undefined;
    if (entry.text) return box.value;
    const text = box.value.trim();
    return text === "" ? NaN : Number(text);
  };
  const submitNow = (form) => {
    if (!form || !form.isConnected) return;
    const label = form.querySelector("label[for]");
    const uuid = label ? label.htmlFor : null;
    const entry = uuid ? forms[uuid] : undefined;
    const draft = entry ? draftOf(form, entry) : undefined;
    if (!socket || draft === undefined) {
      const wait = lastChange + QUIET_MS - performance.now();
      if (wait > 0) setTimeout(() => viserSubmit(form), wait);
      else viserSubmit(form);
      return;
    }
    send({ type: "GuiUpdateMessage", uuid, updates: { value: draft } });
    send({ type: "GuiFormSubmitMessage", uuid: entry.form });
  };
  // A box left with no number was refused; the server sends the value in force, but the
  // page's store never held the empty text, so nothing redraws it: type the value back in
  // (an input event, so Mantine's own text follows). A box holding a number is left alone.
  window.__creeptureRefill = (uuid, text) => {
    const label = document.querySelector(`label[for="${CSS.escape(uuid)}"]`);
    const form = formOf(label);
    const box = form && form.querySelector("input:not([type=checkbox]):not([type=hidden])");
    if (!box || (box.value.trim() !== "" && !Number.isNaN(Number(box.value)))) return;
    Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, "value").set.call(box, text);
    box.dispatchEvent(new Event("input", { bubbles: true }));
  };
  // A slider's box shows its value once React has drawn it: read it after the next frame.
  const afterFrame = (form) => requestAnimationFrame(() => setTimeout(() => submitNow(form), 0));

  // Enter's implicit submission: held back (before viser's handler sees it), sent with the
  // box's value.
  window.addEventListener(
    "submit",
    (event) => {
      const form = event.target;
      if (!(form instanceof HTMLFormElement) || ours.has(form)) return;
      event.preventDefault();
      event.stopPropagation();
      submitNow(form);
    },
    true,
  );

  window.addEventListener(
    "focusout",
    (event) => {
      const input = event.target;
      if (!(input instanceof HTMLInputElement) || input.type === "checkbox") return;
      const form = formOf(input);
      if (!form) return;
      event.stopPropagation();
      submitNow(form);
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
      if (sliding) changed();
    },
    true,
  );
  window.addEventListener(
    "pointermove",
    () => {
      if (sliding) changed(); // a drag sends values as it goes
    },
    true,
  );
  window.addEventListener(
    "pointerup",
    () => {
      const form = sliding;
      sliding = null;
      if (form) {
        changed(); // its last value goes out on release
        afterFrame(form);
      }
    },
    true,
  );
  const STEP_KEYS = ["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "Home", "End", "PageUp", "PageDown"];
  window.addEventListener(
    "keyup",
    (event) => {
      const el = event.target;
      if (!STEP_KEYS.includes(event.key) || !(el instanceof Element)) return;
      if (el.closest(".mantine-Slider-root")) {
        changed(); // the key moved it
        afterFrame(formOf(el));
      }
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
