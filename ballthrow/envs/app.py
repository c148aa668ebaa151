"""The Gymnasium environments as a ballthrow app: ``ballthrow train`` and ``ballthrow evaluate``."""

from ..plugins import App

APP = App(
    name="envs",
    description="Gymnasium environments for the catcher, the batter and the keeper; CMA-ES training",
    commands={"train": "ballthrow.envs.cli", "evaluate": "ballthrow.envs.cli"},
)
