"""The page's URL carries the parameters, so a shared link reproduces the run.

``/workbench?preset=NAME&KEY=TEXT...``: the preset's field texts (none with ``preset=``
empty: the schema's defaults), then each field whose text differs from it: ``KEY=TEXT``, a
vector once per component, ``KEY=`` (empty) for a key the preset has and the pitch leaves out.
The page's own settings (``ensemble``, ``plot.*``, ``view.*``) ride along; the page decodes the
same way (static/workbench/state.js)."""

from __future__ import annotations

from pathlib import Path
from typing import Any
from urllib.parse import urlencode

from ...pitch.loading import apply_overrides, preset_names, read_raw
from ...pitch.schema import from_dict
from . import form

PAGE = "/workbench"


def query(texts: dict[str, Any], base: dict[str, Any], preset: str) -> str:
    """The query string of a pitch's ``texts`` on top of ``preset``'s (whose texts are ``base``)."""
    pairs: list[tuple[str, str]] = [("preset", preset)]
    for key in sorted(set(texts) | set(base)):
        mine, theirs = texts.get(key), base.get(key)
        if mine == theirs:
            continue
        if mine is None:
            pairs.append((key, ""))
        elif isinstance(mine, list):
            pairs += [(key, t) for t in mine] if mine else [(key, "")]
        else:
            pairs.append((key, mine))
    return urlencode(pairs)


def link(pitch: str | None, overrides: list[str]) -> str:
    """The workbench's path for a pitch file or preset with ``--set`` overrides, as the command
    line reads them (checked here: a bad file or value stops before any server starts)."""
    if pitch is None and not overrides:
        return PAGE
    raw, name = read_raw(pitch or "four-seam")
    raw = apply_overrides(raw, overrides)
    from_dict(raw, name=name)
    is_preset = not Path(str(pitch)).exists() and (pitch is None or str(pitch) in preset_names())
    texts = form.texts_of(raw)
    texts.setdefault("name", name)
    base = form.texts_of(read_raw(name)[0]) if is_preset else {}
    return f"{PAGE}?{query(texts, base, name if is_preset else '')}"
