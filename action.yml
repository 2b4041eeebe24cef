name: specc
description: >-
  Check specc specs with workflow annotations (optionally SARIF for code scanning), fail when the
  committed artifacts are stale or a game is unexpectedly unrealizable, and post `specc diff`
  of the changed specs against a pull request's base branch.
branding:
  icon: check-square
  color: blue
inputs:
  specs:
    description: >-
      Spec files or folders to check (folders are searched for *.spec; RPM and PyInstaller
      .spec files are skipped by content). Empty: [tool.specc] specs, else the repository.
    default: ""
  stale:
    description: >-
      "true": recompile the declared artifacts ([tool.specc] artifacts and output) in memory and
      fail when they are stale or unexpectedly unrealizable. "false": skip.
    default: "true"
  solve:
    description: >-
      Further spec files to solve (space separated); fails on an unrealizable game unless the
      spec says `expect unrealizable;`. Empty: none.
    default: ""
  diff-base:
    description: >-
      Base branch for `specc diff` of the changed specs (written to the job summary). Default:
      the pull request's base branch; empty outside pull requests (no diff). Needs the base in
      the clone: actions/checkout with fetch-depth 0 (else the action fetches it).
    default: ${{ github.base_ref }}
  diff-comment:
    description: >-
      "true": also post the diff as a pull request comment (needs `permissions:
      pull-requests: write`).
    default: "false"
  fail-on-diff:
    description: >-
      "true": fail when `specc diff` finds something worse (its --fail-on defaults).
    default: "false"
  sarif:
    description: Also write specc.sarif and upload it to GitHub code scanning ("true"/"false").
    default: "false"
  install:
    description: >-
      What pip installs: the compiler alone by default; e.g. "${{ github.action_path }}[sim]"
      for the runtime's packages too.
    default: ""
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
      env:
        SPECC_INSTALL: ${{ inputs.install }}
      run: python -m pip install "${SPECC_INSTALL:-${{ github.action_path }}}"
    - name: specc check
      shell: bash
      run: specc check --output-format github ${{ inputs.specs }}
    - name: specc check (SARIF)
      if: ${{ always() && inputs.sarif == 'true' }}
      shell: bash
      run: specc check --output-format sarif ${{ inputs.specs }} > specc.sarif || true
    - name: Upload SARIF
      if: ${{ always() && inputs.sarif == 'true' }}
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: specc.sarif
    - name: Stale artifacts and realizability
      if: ${{ always() && inputs.stale == 'true' }}
      shell: bash
      run: specc compile --check --output-format github
    - name: Realizability of further specs
      if: ${{ always() && inputs.solve != '' }}
      shell: bash
      run: specc compile --output-format github ${{ inputs.solve }} -o "$RUNNER_TEMP/specc-solve"
    - name: specc diff against the base branch
      if: ${{ always() && inputs.diff-base != '' }}
      shell: bash
      env:
        BASE: ${{ inputs.diff-base }}
        COMMENT: ${{ inputs.diff-comment }}
        FAIL: ${{ inputs.fail-on-diff }}
        GH_TOKEN: ${{ github.token }}
        PR: ${{ github.event.pull_request.number }}
      run: |
        git rev-parse -q --verify "origin/$BASE" >/dev/null || git fetch --no-tags origin "$BASE"
        rev="origin/$BASE"
        out="$RUNNER_TEMP/specc-diff.md"
        echo "## specc diff against $BASE" > "$out"
        status=0
        # the changed specc specs (foreign .spec files and libraries left out by specc ls)
        mapfile -t changed < <(git diff --name-only --diff-filter=AMR "$rev"...HEAD \
          -- '*.spec' '*.structuredslugs' '*.slugsin' '*.tlsf')
        if [ ${#changed[@]} -gt 0 ]; then mapfile -t changed < <(specc ls "${changed[@]}"); fi
        for f in "${changed[@]}"; do
          if ! git cat-file -e "$rev:$f" 2>/dev/null; then
            echo "- \`$f\`: new" >> "$out"; continue
          fi
          echo '```' >> "$out"
          specc diff "$f" --rev "$rev" --output-format human >> "$out" || status=$?
          echo '```' >> "$out"
        done
        [ ${#changed[@]} -eq 0 ] && echo "No spec changed." >> "$out"
        cat "$out" >> "$GITHUB_STEP_SUMMARY"
        if [ "$COMMENT" = "true" ] && [ -n "$PR" ]; then gh pr comment "$PR" --body-file "$out"; fi
        if [ "$status" -ge 2 ]; then exit "$status"; fi
        if [ "$FAIL" = "true" ]; then exit "$status"; fi
