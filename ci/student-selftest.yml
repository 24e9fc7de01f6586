# quadgrader: self-test a student's submission on every push.
# Copy to .github/workflows/selftest.yml in the student's repository (the unpacked student kit).
# The job fails when a public scenario fails; the HTML report is uploaded as an artifact and a
# markdown summary appears on the run's page. See ci/README.md.
name: grader selftest
on:
  push:
  pull_request:
  workflow_dispatch:
permissions:
  contents: read
jobs:
  selftest:
    runs-on: ubuntu-24.04
    timeout-minutes: 20
    env:
      # the directory holding controller.py, circle.py and diamond.py (or the same as .m files)
      SUBMISSION: my_submission
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install the grader
        id: install
        run: |
          sudo apt-get update -qq
          sudo apt-get install -y -qq --no-install-recommends bubblewrap
          # a Matlab submission: GNU Octave runs it (octave-control brings lqr)
          if ls "$SUBMISSION"/*.m >/dev/null 2>&1; then
            sudo apt-get install -y -qq --no-install-recommends octave octave-control
          fi
          # Ubuntu 24.04 blocks unprivileged user namespaces, which the sandbox uses
          sudo sysctl -w kernel.apparmor_restrict_unprivileged_userns=0 || true
          python -m pip install --upgrade pip
          python -m pip install -e .
      - name: Self-test on the public scenarios
        id: selftest
        run: grader selftest "$SUBMISSION" --out reports --junit reports/junit.xml
      - name: Job summary
        id: summary
        if: always()
        run: python -m grader.summary "reports/$(basename "$SUBMISSION")/results.json" >> "$GITHUB_STEP_SUMMARY"
      - name: Upload the HTML report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: grader-report
          path: reports/
          if-no-files-found: warn
