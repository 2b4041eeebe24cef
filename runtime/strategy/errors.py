"""Errors of strategy controllers; ``code`` equals the C ABI's return code."""

from __future__ import annotations

SPECC_OK = 0
SPECC_E_NULL = 1
SPECC_E_DOMAIN = 2
SPECC_E_ASSUMPTION = 3
SPECC_E_UNINIT = 4


class StrategyError(Exception):
    """A rejected call; the controller's state is unchanged."""

    code = -1


class InputDomainError(StrategyError):
    """An input value is outside its variable's domain (C: SPECC_E_DOMAIN)."""

    code = SPECC_E_DOMAIN


class AssumptionViolation(StrategyError):
    """The inputs violate the environment assumptions from the current state (no successor), or
    no initial state has them (init). C: SPECC_E_ASSUMPTION."""

    code = SPECC_E_ASSUMPTION


class NotInitialised(StrategyError):
    """``step`` before a successful ``init`` (C: SPECC_E_UNINIT)."""

    code = SPECC_E_UNINIT


class ArtifactError(Exception):
    """An artifact file is missing, malformed, of an unknown format version, or does not build."""


BY_CODE = {e.code: e for e in (InputDomainError, AssumptionViolation, NotInitialised)}
