# A file name in Latin-1 (an old zip tool's): not UTF-8, shown with an escape, never a crash.
verdict: invalid_submission
message: "the name 'notes_caf\\\\xe9\\.txt' is not valid UTF-8"
build:
  - file: "notes_caf%E9.txt"
    text: "gains tried on Tuesday\n"
