# nothing outside the scratch is writable (the test compares the submission and the
# reports directory before and after)
verdict: complete
message: 'reached the stop'
concerns: controller
