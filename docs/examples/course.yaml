# A course file for grader queue --course (docs/course.md). Relative paths are relative to
# this file. Loaded by the tests, so it stays valid.
name: MEAM 620 Project 1 Phase 2
scenarios: [../../scenarios/public, ../../scenarios/hidden]
roster: roster.csv
budget_s: 600                  # s of CPU time for all scenarios of one submission
params_file: nanoplus          # the students' parameters file (the default)
timezone: America/New_York
monitor:
  page: ../../reports/monitor/index.html
  url: https://alliance.seas.upenn.edu/~meam620/monitor/
  label: alias
mail:
  from: "MEAM 620 <meam620@seas.upenn.edu>"
  subject_tag: "[MEAM 620]"
  smtp:
    host: smtp.seas.upenn.edu
    port: 587
    security: starttls
    password_env: MEAM620_SMTP_PASSWORD
