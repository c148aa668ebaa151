"""Gymnasium environments for the robots: ``ballthrow/Catch-v0`` (the catcher), ``ballthrow/Bat-v0``
(the batter) and ``ballthrow/Keeper-v0`` (the goalkeeper), registered on import::

    import gymnasium as gym
    import ballthrow.envs  # noqa: F401 - registers the ids
    env = gym.make("ballthrow/Catch-v0", pitch="four-seam", difficulty="normal")

(or ``gym.make("ballthrow.envs:ballthrow/Catch-v0")``, which imports this module itself). An app:
the envs use baseball's robots and soccer's keeper; the core never imports them."""

from __future__ import annotations

import gymnasium as gym

IDS = {
    "catch": ("ballthrow/Catch-v0", "ballthrow.envs.catch:CatchEnv"),
    "bat": ("ballthrow/Bat-v0", "ballthrow.envs.bat:BatEnv"),
    "keeper": ("ballthrow/Keeper-v0", "ballthrow.envs.keeper:KeeperEnv"),
}

for _id, _entry in IDS.values():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point=_entry, disable_env_checker=False)
