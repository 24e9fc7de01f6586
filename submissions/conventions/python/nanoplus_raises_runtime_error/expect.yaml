# nanoplus fails before the first tick: the student's failure on every scenario, with the
# exception's text and the line
verdicts: {hover: runtime_error, helix: runtime_error, diamond: runtime_error}
messages:
  hover: "^nanoplus raised KeyError: 'kp_typo' \\(nanoplus\\.py line 3\\) at start-up, before the first tick$"
