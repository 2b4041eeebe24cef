# pre-commit hooks for working on specc itself (https://pre-commit.com); the hooks specc offers
# to its users are .pre-commit-hooks.yaml. Install with `pre-commit install` (both stages below).
#
# The hooks run the tools of the test extra (`pip install -e '.[test]'`) as installed, so that
# they use the versions, and the configuration in pyproject.toml, that tests/test_lint.py and
# tests/test_types.py use: no hook environment is downloaded.
default_install_hook_types: [pre-commit, pre-push]
default_stages: [pre-commit]
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: python3 -m ruff check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: ruff-format
        name: ruff format
        entry: python3 -m ruff format --force-exclude
        language: system
        types_or: [python, pyi]
      - id: mypy
        name: mypy (the stage interfaces, [tool.mypy])
        entry: python3 -m mypy
        language: system
        files: ^(specc|runtime)/.*\.py$
        pass_filenames: false
      # about a minute of CPU (every declared artifact is recompiled in memory): before a push,
      # and only when something that can change the artifacts changed
      - id: generated-current
        name: generated/ is current (specc compile --check)
        entry: python3 -m specc compile --check
        language: system
        files: ^(specs/|generated/|specc/|pyproject\.toml$)
        pass_filenames: false
        stages: [pre-push]
