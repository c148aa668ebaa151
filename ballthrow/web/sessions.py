"""Games in play on the server (a pitcher's round, a shoot-out), kept by id: 128 random bits,
URL-safe, so nothing but the id finds one, and one player's requests never touch another's.
The least recently used go first past ``limit``."""

from __future__ import annotations

import secrets
from collections import OrderedDict
from collections.abc import Callable
from typing import Generic, TypeVar

from .http import ApiError

T = TypeVar("T")
LIMIT = 10_000  # games kept in memory


class Sessions(Generic[T]):
    """``make(id, name, difficulty, seed)`` builds one; an unknown id is a 404 naming ``field``."""

    def __init__(self, make: Callable[[str, str, str, int], T], what: str, field: str, limit: int = LIMIT):
        self._items: OrderedDict[str, T] = OrderedDict()
        self.make, self.what, self.field, self.limit = make, what, field, limit

    def new(self, name: str, difficulty: str) -> T:
        sid = secrets.token_urlsafe(16)
        self._items[sid] = item = self.make(sid, name, difficulty, secrets.randbits(128))
        while len(self._items) > self.limit:
            self._items.popitem(last=False)
        return item

    def get(self, sid: str) -> T:
        item = self._items.get(sid)
        if item is None:
            raise ApiError(404, f"unknown {self.what} (it never existed, or it was dropped to make room)", self.field)
        self._items.move_to_end(sid)
        return item
