# quadgrader: grade the whole class, hidden scenarios included, in the instructor's private
# grading repository. Copy to .github/workflows/grade.yml there. See ci/README.md.
#
# Hidden scenarios come from one of:
#   - the secret HIDDEN_SCENARIOS_TGZ: base64 of a tar.gz of the hidden *.yaml files
#       (tar czf - -C my-hidden . | base64 -w0), or
#   - a private repository (vars.HIDDEN_SCENARIOS_REPO, e.g. course/hidden-scenarios) read
#       with the deploy key in the secret HIDDEN_SCENARIOS_DEPLOY_KEY.
# They are written under $RUNNER_TEMP and never printed; the reports shown to students
# carry only a hidden scenario's name, verdict and points.
name: grade the class
on:
  workflow_dispatch:
permissions:
  contents: read
jobs:
  grade:
    runs-on: ubuntu-24.04
    timeout-minutes: 120
    env:
      SUBMISSIONS_DIR: submissions-to-grade
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install the grader
        id: install
        run: |
          sudo apt-get update -qq
          # octave, octave-control: GNU Octave grades the Matlab submissions of the class
          sudo apt-get install -y -qq --no-install-recommends bubblewrap octave octave-control
          sudo sysctl -w kernel.apparmor_restrict_unprivileged_userns=0 || true
          python -m pip install --upgrade pip
          python -m pip install -e .
      - name: Hidden scenarios from a private repository
        if: vars.HIDDEN_SCENARIOS_REPO != ''
        uses: actions/checkout@v4
        with:
          repository: ${{ vars.HIDDEN_SCENARIOS_REPO }}
          ssh-key: ${{ secrets.HIDDEN_SCENARIOS_DEPLOY_KEY }}
          path: .hidden-checkout
      - name: Hidden scenarios from a secret
        id: hidden
        env:
          HIDDEN_SCENARIOS_TGZ: ${{ secrets.HIDDEN_SCENARIOS_TGZ }}
        run: |
          set +x
          hidden="$RUNNER_TEMP/hidden-scenarios"
          mkdir -p "$hidden"
          chmod 700 "$hidden"
          if [ -n "${HIDDEN_SCENARIOS_TGZ:-}" ]; then
            printf '%s' "$HIDDEN_SCENARIOS_TGZ" | base64 -d | tar xzf - -C "$hidden" --no-same-owner
          elif [ -d .hidden-checkout ]; then
            find .hidden-checkout -name '*.yaml' -exec cp {} "$hidden"/ \;
            rm -rf .hidden-checkout
          else
            echo "::error::no hidden scenarios: set the secret HIDDEN_SCENARIOS_TGZ or the variable HIDDEN_SCENARIOS_REPO"
            exit 2
          fi
          echo "hidden scenario files: $(find "$hidden" -name '*.yaml' | wc -l)"
          echo "dir=$hidden" >> "$GITHUB_OUTPUT"
      - name: Grade every submission
        run: |
          grader grade "$SUBMISSIONS_DIR" --scenarios scenarios/public "${{ steps.hidden.outputs.dir }}" \
            --out reports --junit reports/junit.xml
      - name: Job summary
        if: always()
        run: |
          for results in reports/*/results.json; do
            [ -e "$results" ] && python -m grader.summary "$results" >> "$GITHUB_STEP_SUMMARY"
          done
          true
      - name: Remove the hidden scenarios
        if: always()
        run: rm -rf "$RUNNER_TEMP/hidden-scenarios"
      - name: Upload the reports, class page and grades.csv
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: class-reports
          path: reports/
          retention-days: 30
