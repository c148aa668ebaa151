"""Named registries (force laws, balls, arenas, judges): one place that knows what exists.

A registry is filled by the modules that define its entries (a decorator at the definition):
the core's own modules are listed in the registry's constructor, and the plugins' (the sports and
apps, :mod:`ballthrow.plugins`) under the registry's ``key``; all are imported on first use, so
importing ballthrow stays cheap and no module has to import every other one.
Unknown names raise :class:`UnknownNameError`, whose message lists the valid names."""

from __future__ import annotations

import importlib
import threading
from collections.abc import Callable, Iterator
from typing import Generic, TypeVar

from . import plugins
from .errors import UnknownNameError

T = TypeVar("T")


class Registry(Generic[T]):
    def __init__(self, what: str, modules: tuple[str, ...] = (), key: str | None = None):
        """``modules``: the core's modules that fill it; ``key``: the plugins' entry for it
        (:data:`ballthrow.plugins.KEYS`), whose modules are imported too."""
        if key is not None and key not in plugins.KEYS:
            raise ValueError(f"registry key {key!r} is not one of {plugins.KEYS}")
        self.what = what
        self.key = key
        self._modules = modules
        self._entries: dict[str, T] = {}
        self._loaded = False
        self._loading = False
        self._lock = threading.RLock()  # held while the modules are imported
        # held only to change the entries, never while importing: a module that another thread
        # is importing registers its entries while this thread waits, inside _load, for that
        # module's import lock (one lock for both deadlocked two first requests of the server)
        self._entries_lock = threading.Lock()

    def _load(self) -> None:
        if self._loaded:
            return
        with self._lock:
            if self._loaded or self._loading:  # a module being imported asks again: it sees what is there
                return
            self._loading = True
            try:
                extra = plugins.modules_for(self.key) if self.key is not None else []
                for module in (*self._modules, *extra):
                    importlib.import_module(module)
                self._loaded = True
            finally:
                self._loading = False

    def add(self, name: str, entry: T) -> T:
        with self._entries_lock:
            if name in self._entries and self._entries[name] is not entry:
                raise ValueError(f"{self.what} {name!r} is registered twice")
            self._entries[name] = entry
        return entry

    def register(self, name: str) -> Callable[[T], T]:
        """Decorator: ``@LAWS.register("paper")``."""
        return lambda entry: self.add(name, entry)

    def remove(self, name: str) -> None:
        with self._entries_lock:
            self._entries.pop(name, None)

    def get(self, name: str) -> T:
        self._load()
        try:
            return self._entries[name]
        except (KeyError, TypeError):
            raise UnknownNameError(self.what, name, self._entries) from None

    def names(self) -> list[str]:
        self._load()
        return sorted(self._entries)

    def in_order(self) -> list[str]:
        """The names in the order they were registered (the core's first, then each plugin's)."""
        self._load()
        return list(self._entries)

    def values(self) -> list[T]:
        return [self._entries[n] for n in self.in_order()]

    def __contains__(self, name: object) -> bool:
        self._load()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())


def resolve(ref: str) -> object:
    """The object ``"package.module:name"`` names, imported on first use (a hook an entity
    declares by name, so declaring it costs no import)."""
    module, _, name = ref.partition(":")
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as e:
        raise ValueError(f"cannot resolve {ref!r} ({e.__class__.__name__}: {e})") from e
