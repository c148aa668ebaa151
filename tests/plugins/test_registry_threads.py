"""A registry loaded on one thread while another thread imports one of its modules: the module
registers its entries, the load finishes, nothing deadlocks (the server's first two requests,
a scene compiled on a worker thread and a prop looked up on the event loop, once did)."""

import sys
import threading
import time
import types

from ballthrow.registry import Registry


def test_a_module_registering_while_another_thread_loads_the_registry(tmp_path, monkeypatch):
    hook = types.ModuleType("bt_registry_hook")
    hook.entered, hook.proceed = threading.Event(), threading.Event()
    hook.REG = reg = Registry("thing", modules=("bt_registry_mod",))
    monkeypatch.setitem(sys.modules, "bt_registry_hook", hook)
    (tmp_path / "bt_registry_mod.py").write_text(
        "import bt_registry_hook as h\nh.entered.set()\nh.proceed.wait(30)\nh.REG.add('x', 1)\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "bt_registry_mod", raising=False)
    found = []
    importer = threading.Thread(target=lambda: __import__("bt_registry_mod"), daemon=True)
    importer.start()  # holds the module's import lock, and waits
    assert hook.entered.wait(30)
    loader = threading.Thread(target=lambda: found.append("x" in reg), daemon=True)
    loader.start()  # takes the registry's load lock, then waits for the module's import lock
    deadline = time.monotonic() + 30
    while not reg._loading:  # the loader is inside the load
        assert time.monotonic() < deadline
        time.sleep(0.01)  # the poll's interval
    hook.proceed.set()  # the module now registers its entry
    importer.join(30)
    loader.join(30)
    assert not importer.is_alive() and not loader.is_alive(), "deadlocked"
    assert found == [True] and reg.get("x") == 1
