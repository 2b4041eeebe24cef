"""specc.locomotion: the action-planner games (Sec. VI-B, VI-C of the paper).

``action_games(domain, name) -> list[Game]`` (called by ``specc.pipeline`` for specs with a
robot block) and ``explain(domain, name) -> str`` (``specc rom explain FILE``); both take the
checked ``DomainSpec``. Diagnostic codes: ``specc.diagnostics.locomotion_codes``. See
``specc.locomotion.discrete`` (abstraction), ``.game`` (GR(1) encoding), ``.compose``
(composition with the navigation game) and ``.explicit`` (an explicit model of the same game
for tests and random plays).
"""

from specc.locomotion.compose import action_games, game_keys
from specc.locomotion.discrete import TURNS, FineModel
from specc.locomotion.explain import explain
from specc.locomotion.game import action_game
from specc.locomotion.model import build_model, rom_analysis

__all__ = [
    "action_games",
    "game_keys",
    "action_game",
    "build_model",
    "rom_analysis",
    "explain",
    "FineModel",
    "TURNS",
]
