# an endless loop at import: the import deadline stops it
verdict: timeout
message: 'importing the submission took more than 2 s \(limit 2 s\)'
concerns: import of the submission
limits: {import_s: 2.0}
