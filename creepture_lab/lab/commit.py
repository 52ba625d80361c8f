"""Typed values applied whole, or not at all.

viser's number boxes (and a slider's box) send every keystroke, so a value typed as
``0.9`` arrived as ``0``, then ``0.9``, each applied in turn. Here each control sits in a
form of its own: what the browser sends while the user types or drags is a draft, and it
is applied only when the form is submitted, on Enter, when the box loses focus or when a
slider is released (``web_assets/commit.js`` submits on the last two, as ipywidgets'
``continuous_update=False`` boxes do). The page sends the value the box shows just before
the submit, past viser's throttle (which can drop keystrokes), so what is applied is what
the user sees; each form is registered with the page for that. A draft that is refused
leaves the box and the run as they were, with a one-line message.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import viser
from viser import _messages

from .. import ConfigError
from . import assets
from .common import Notify

Apply = Callable[[Any, viser.ClientHandle | None], None]  # raises ConfigError to refuse


def install_script(server: viser.ViserServer) -> None:
    """Send the page script to every client, now and on connecting (viser keeps a
    RunJavascriptMessage for new clients, as it does for Plotly's script)."""
    server.gui._websock_interface.queue_message(  # viser's own route for page scripts
        _messages.RunJavascriptMessage(source=assets.text("commit.js")))


@contextmanager
def form(gui: viser.GuiApi) -> Iterator[viser.GuiFormHandle]:
    """A form with no header around the control added inside it."""
    with gui.add_form(None) as handle:
        yield handle


class Committed:
    """A control whose value is applied by ``apply`` on commit only. ``current`` gives the
    value in force, shown again after a refusal."""

    def __init__(self, container: viser.GuiFormHandle, handle: Any, label: str,
                 apply: Apply, current: Callable[[], Any], notify: Notify) -> None:
        self.handle, self.label, self.form = handle, label, container
        self._apply, self._current, self._notify = apply, current, notify
        container.on_submit(self._submitted)
        _register(handle, container)

    def _submitted(self, event: viser.GuiEvent) -> None:
        draft, now = self.handle.value, self._current()
        if draft == now:
            self.show(now, force=True)  # the box may show what it never sent ("", "abc")
            return
        empty = isinstance(draft, float) and math.isnan(draft)  # the page's "no number"
        try:
            if empty:
                raise ConfigError(f"{self.label} must be a number")
            self._apply(draft, event.client)
        except ConfigError as exc:
            self._notify(event.client, "Setting refused", f"{exc}; {self.label} stays "
                         f"{_text(now)}")
            self.show(now, force=True)
            if empty:
                self._refill(event.client, now)
            return
        self.show(self._current(), force=True)  # the page's slider may lag its box

    def _refill(self, client: viser.ClientHandle | None, value: Any) -> None:
        """Write ``value`` back into a box the user left with no number. The page's store
        never held the empty text, so the value sent back changes nothing there and the
        box would stay empty; ``commit.js`` types it in (on that page only: a page opened
        later shows the store's value)."""
        if client is None:
            return
        call = f"window.__creeptureRefill?.({json.dumps(self.handle._impl.uuid)}, " \
               f"{json.dumps(_text(value))});"
        client._websock_connection.queue_message(_messages.RunJavascriptMessage(source=call))

    def show(self, value: Any, force: bool = False) -> None:
        """Put ``value`` in the box (``force``: send it even if the server thinks the box
        already holds it, as after a keystroke the client kept to itself)."""
        if self.handle.value != value:
            self.handle.value = value
        elif force:
            _send(self.handle, _messages.GuiUpdateMessage(self.handle._impl.uuid,
                                                          {"value": value}))


def _register(handle: Any, container: viser.GuiFormHandle) -> None:
    """Tell the page (``commit.js``) which form ``handle`` sits in, and whether it holds
    text; viser keeps the message for clients that connect later."""
    entry = json.dumps({"form": container._impl.uuid, "text": isinstance(handle.value, str)})
    _send(handle, _messages.RunJavascriptMessage(
        source=f"(window.__creeptureForms ??= {{}})[{json.dumps(handle._impl.uuid)}] = "
               f"{entry};"))


def _send(handle: Any, message: _messages.Message) -> None:
    """Queue ``message`` for every client of ``handle``'s GUI (viser's own route)."""
    handle._impl.gui_api._websock_interface.queue_message(message)


def _text(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def committed(gui: viser.GuiApi, make: Callable[[], Any], label: str, apply: Apply,
              current: Callable[[], Any], notify: Notify) -> Committed:
    """Build a control with ``make`` inside a form of its own, applied on commit."""
    with form(gui) as container:
        handle = make()
    return Committed(container, handle, label, apply, current, notify)
