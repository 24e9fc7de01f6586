# confine.py, protocol.py and student_api.py in the submission: the bootstrap has
# loaded its own before the submission joins sys.path, so they are never imported
verdict: complete
message: 'reached the stop'
concerns: controller
readable: [/etc/passwd]
