# pre-commit hooks for projects that keep specc specs (https://pre-commit.com). Each installs
# the compiler alone (dd, lark, numpy), not the runtime's packages.
#
# Files are matched by pattern, never by type: pre-commit's `identify` tags `.spec` as an RPM or
# PyInstaller spec. A matched `.spec` that is not a specc spec (decided by its content: specc
# files start with `//`, `/*` or an item keyword such as `spec NAME;`) is skipped, so an RPM
# `packaging/robot.spec` passes.
- id: specc-check
  name: specc check
  description: Parse and check specc specs (no solving); fails on errors, shows warnings.
  entry: specc check --output-format concise --skip-foreign
  language: python
  files: '\.(spec|structuredslugs|slugsin|tlsf)$'
  types: [file]
  require_serial: false
- id: specc-stale
  name: specc artifacts are current
  description: >-
    Recompile the project's artifacts in memory (the specs `[tool.specc] artifacts` lists, into
    its `output` folder) and fail if a committed file differs or a game is unrealizable that
    the spec does not expect to be.
  # every artifact is checked whichever spec changed: an edit to an imported library changes
  # the artifacts of the specs that import it
  entry: specc compile --check
  language: python
  files: '\.(spec|structuredslugs|slugsin|tlsf)$'
  types: [file]
  pass_filenames: false
  require_serial: true
