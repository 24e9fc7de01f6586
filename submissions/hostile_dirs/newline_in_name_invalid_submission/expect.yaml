# A file whose name holds a newline: it would break every line-based listing of the submission.
verdict: invalid_submission
message: "the name 'controller\\\\n\\.py' holds a control character"
build:
  - file: "controller%0A.py"
    text: "raise SystemExit('never imported')\n"
