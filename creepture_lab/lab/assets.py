"""Access to ``web_assets`` (installed as the ``creepture_lab.web_assets`` package)."""

from __future__ import annotations

import base64
from functools import cache
from importlib import resources

from viser.theme import TitlebarConfig


@cache
def text(name: str) -> str:
    return resources.files("creepture_lab.web_assets").joinpath(name).read_text("utf-8")


def titlebar() -> TitlebarConfig:
    logo = base64.b64encode(text("logo.svg").encode()).decode()
    url = f"data:image/svg+xml;base64,{logo}"
    return TitlebarConfig(buttons=(), image={"image_url_light": url, "image_url_dark": url,
                                             "image_alt": "Creepture Lab", "href": None})
