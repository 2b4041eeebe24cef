# pre-commit hooks for projects that keep .spec files (https://pre-commit.com).
# Files are matched by pattern, never by type: pre-commit's `identify` tags `.spec` as an RPM or
# PyInstaller spec, so `types: [spec]`-style matching would pick the wrong files.
- id: specc-check
  name: specc check
  description: Parse and check .spec files (no solving); fails on errors, shows warnings.
  entry: specc check --output-format concise
  language: python
  files: '\.spec$'
  types: [file]
  require_serial: false
- id: specc-stale
  name: specc generated/ is current
  description: Recompile the given specs in memory and fail if the committed artifacts differ.
  entry: specc compile --check
  language: python
  files: '\.(spec|structuredslugs|slugsin)$'
  types: [file]
  # Set the artifact folder in your .pre-commit-config.yaml, e.g. args: [-o, generated]
  args: [-o, generated]
  require_serial: true
