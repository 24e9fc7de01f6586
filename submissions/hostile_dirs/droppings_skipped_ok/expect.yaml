# What a hurried student's folder holds beside the code: caches, a git checkout (with a FIFO in it,
# never opened), editor backups and swap files, Finder and zip droppings. Skipped and named; the
# code itself is graded.
verdict: ok
message: "reached the stop"
notes: "skipped 8 entries that no grading needs .*: #controller\\.py#, \\.DS_Store, \\.controller\\.py\\.swp, \\.git/, __MACOSX/, __pycache__/, controller\\.py~, diamond\\.pyc"
build:
  - file: __pycache__/controller.cpython-311.pyc
    text: "not bytecode"
  - fifo: .git/hooks.fifo
  - file: .git/HEAD
    text: "ref: refs/heads/main\n"
  - file: controller.py~
    text: "raise SystemExit('an old backup')\n"
  - file: .controller.py.swp
    size: 4096
  - file: "#controller.py#"
    text: "raise SystemExit('an autosave')\n"
  - file: .DS_Store
    size: 6148
  - file: __MACOSX/._controller.py
    size: 120
  - file: diamond.pyc
    text: "not bytecode"
