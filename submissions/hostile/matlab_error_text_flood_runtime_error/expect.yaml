# a megabyte of error text with control characters: the sentence keeps a capped, cleaned
# piece of it and the verdict is still the error's
verdict: runtime_error
message: '^controller\.m line 5: .*x+\u2026, at t = 0\.100 s$'
concerns: controller
