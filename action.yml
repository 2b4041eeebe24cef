name: specc
description: >-
  Check .spec files with workflow annotations, optionally upload SARIF to code scanning, and fail
  when the committed generated/ artifacts are stale.
branding:
  icon: check-square
  color: blue
inputs:
  specs:
    description: Spec files or globs (bash globstar), space separated.
    default: "specs/**/*.spec"
  generated:
    description: Artifact folder to check for staleness; empty to skip the check.
    default: generated
  sarif:
    description: Also write specc.sarif and upload it to GitHub code scanning ("true"/"false").
    default: "false"
  python-version:
    description: Python used to install specc.
    default: "3.11"
runs:
  using: composite
  steps:
    - uses: actions/setup-python@v5
      with:
        python-version: ${{ inputs.python-version }}
    - name: Install specc
      shell: bash
      run: python -m pip install "${{ github.action_path }}"
    - name: specc check
      shell: bash
      run: |
        shopt -s globstar nullglob
        specc check --output-format github ${{ inputs.specs }}
    - name: specc check (SARIF)
      if: ${{ always() && inputs.sarif == 'true' }}
      shell: bash
      run: |
        shopt -s globstar nullglob
        specc check --output-format sarif ${{ inputs.specs }} > specc.sarif || true
    - name: Upload SARIF
      if: ${{ always() && inputs.sarif == 'true' }}
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: specc.sarif
    - name: Stale artifacts
      if: ${{ inputs.generated != '' }}
      shell: bash
      run: |
        shopt -s globstar nullglob
        specc compile --check ${{ inputs.specs }} -o "${{ inputs.generated }}"
