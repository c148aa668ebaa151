"""Games in play (a pitcher's round, a shoot-out), kept in the game's database (:mod:`.db`), not in
a process's memory: a server killed at any instant and started again, or any of several server
processes, continues every game where it stopped.

A game is one row of ``games``: its id (128 random bits, URL-safe, so nothing but the id finds
one), its kind, its state as JSON, its version (the moves played) and the answer to its last move.
A move is one transaction (:meth:`Sessions.save`): the new state, written only over the version it
was played from (another process that played a move in between wins, this one is refused), and the
round's high score in the same commit when the move ends it: never lost, never written twice. The
last answer is kept so that a client that lost it (the server died before it arrived) asks again
with the same move number and gets the very same answer (:meth:`Sessions.replay`).

Games untouched for ``KEEP_S`` are dropped as new ones are made."""

from __future__ import annotations

import asyncio
import json
import secrets
import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Generic, Protocol, TypeVar

from .db import Conn, Database
from .http import ApiError, number

KEEP_S = 30 * 24 * 3600.0  # a game untouched for 30 days is dropped
SCHEMA = """
CREATE TABLE IF NOT EXISTS games (
    id TEXT PRIMARY KEY,
    kind TEXT NOT NULL,
    state TEXT NOT NULL,
    version INTEGER NOT NULL,
    last TEXT,
    created {FLOAT} NOT NULL,
    updated {FLOAT} NOT NULL
);
CREATE INDEX IF NOT EXISTS games_updated ON games (updated);
"""


class Stored(Protocol):
    id: str
    score_id: int | None

    def to_dict(self) -> dict[str, Any]: ...

    @property
    def moves(self) -> int: ...


T = TypeVar("T", bound=Stored)


@dataclass
class Loaded(Generic[T]):
    game: T
    version: int  # the moves played when it was read: a save writes over this version only
    last: dict[str, Any] | None  # the answer to the last move


class Sessions(Generic[T]):
    """``make(id, name, difficulty, seed)`` builds a new one, ``load(dict)`` one from its stored
    state (``to_dict()``); ``kind`` keeps one game's ids from finding another's; an unknown id is
    a 404 naming ``field``."""

    def __init__(self, db: Database, kind: str, make: Callable[[str, str, str, int], T],
                 load: Callable[[dict[str, Any]], T], what: str, field: str):  # fmt: skip
        self.db, self.kind, self.make, self.load, self.what, self.field = db, kind, make, load, what, field
        self._locks: weakref.WeakValueDictionary[str, asyncio.Lock] = weakref.WeakValueDictionary()
        db.script(SCHEMA)

    def lock(self, sid: str) -> asyncio.Lock:
        """This process's lock on one game: its moves one at a time here (other processes: ``save``)."""
        lk = self._locks.get(sid)
        if lk is None:
            self._locks[sid] = lk = asyncio.Lock()
        return lk

    # blocking calls: run them with asyncio.to_thread ---------------------------------------
    def new(self, name: str, difficulty: str) -> T:
        sid = secrets.token_urlsafe(16)
        game = self.make(sid, name, difficulty, secrets.randbits(128))
        now = time.time()
        with self.db.transaction() as con:
            con.execute("DELETE FROM games WHERE updated < ?", (now - KEEP_S,))
            con.execute("INSERT INTO games (id, kind, state, version, last, created, updated) VALUES (?, ?, ?, ?, ?, ?, ?)",
                        (sid, self.kind, json.dumps(game.to_dict()), game.moves, None, now, now))  # fmt: skip
        return game

    def read(self, sid: str) -> Loaded[T]:
        rows = self.db.query("SELECT state, version, last FROM games WHERE id = ? AND kind = ?", (sid, self.kind))
        if not rows:
            raise ApiError(404, f"unknown {self.what} (it never existed, or it was dropped after 30 days unplayed)",
                           self.field)  # fmt: skip
        state, version, last = rows[0]
        return Loaded(self.load(json.loads(state)), int(version), json.loads(last) if last else None)

    def get(self, sid: str) -> T:
        return self.read(sid).game

    def save(self, loaded: Loaded[T], answer: dict[str, Any], score: Callable[[Conn], int] | None = None) -> None:
        """The move just played on ``loaded.game``, and ``answer`` (the reply, kept for a replay), in
        one transaction; ``score`` (the round is over) writes its high score in the same one and
        its id goes into the game and the answer. A 409 if another process moved this game first
        (nothing of this move is kept)."""
        game = loaded.game
        with self.db.transaction() as con:
            if score is not None and game.score_id is None:
                game.score_id = score(con)
            if game.score_id is not None:
                answer["score_id"] = game.score_id
            cur = con.execute("UPDATE games SET state = ?, version = ?, last = ?, updated = ? WHERE id = ? AND version = ?",
                              (json.dumps(game.to_dict()), game.moves, json.dumps(answer), time.time(), game.id,
                               loaded.version))  # fmt: skip
            if cur.rowcount != 1:
                raise _Conflict()
        return None


def move_number(body: dict[str, Any], key: str, played: int, finished: bool, what: str) -> int | None:
    """The optional move number a client sends (1 for the first): the last one again is a replay
    (its answer was lost), the next one is played, anything else is a 409 that changes nothing."""
    n = number(body, key, 1, 10_000)
    if n is None:
        return None
    if n != int(n):
        raise ApiError(400, f"{key}: expected a whole number, got {n:g}", key)
    n = int(n)
    if n == played and played > 0:
        return n
    if finished:
        return None  # the caller's 409: the round is over
    if n != played + 1:
        raise ApiError(409, f"{key}: {n}, but this {what} is at {played + 1} ({played} played)", key)
    return n


class _Conflict(ApiError):
    def __init__(self) -> None:
        super().__init__(409, "another move of this game was played at the same time: that one counted, this one did not "
                              "(reload the game)", "game")  # fmt: skip
