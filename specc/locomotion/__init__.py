"""specc.locomotion: the action-planner games (Sec. VI-B, VI-C of the paper).

``action_games(domain, name) -> list[Game]`` (called by the language front end for specs with a
locomotion block) and ``explain(path) -> str`` (``specc rom explain FILE``). See
``specc.locomotion.discrete`` (abstraction), ``.game`` (GR(1) encoding), ``.compose``
(composition with the navigation game) and ``.explicit`` (an explicit model of the same game
for tests and random plays).
"""
from __future__ import annotations

from specc.locomotion.compose import action_games, game_keys
from specc.locomotion.discrete import FineModel, TURNS
from specc.locomotion.explain import explain
from specc.locomotion.game import action_game
from specc.locomotion.model import build_model, rom_analysis

__all__ = ["action_games", "game_keys", "action_game", "build_model", "rom_analysis", "explain",
           "FineModel", "TURNS"]
