# A folder inside a folder, 200 levels down, a module at the bottom.
verdict: invalid_submission
message: "'d/d/d/.*/d' is 17 directory levels deep, over the limit of 16 \\(max_depth\\)"
build:
  - tree: d
    depth: 200
    leaf: deep.py
