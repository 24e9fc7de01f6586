# the exception's text reaches the sentence cleaned (no control characters, one line) and
# cut to 200 characters; the whole traceback stays in the captured output, itself capped
verdict: runtime_error
message: '^controller raised ValueError: \[31mBOOM \[0m <script>alert\(1\)</script> (spam )+spam… \(controller\.py line 7\) at t = 0\.100 s$'
concerns: controller
