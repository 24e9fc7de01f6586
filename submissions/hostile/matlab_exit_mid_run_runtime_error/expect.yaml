# exit mid-run: the stand-in turns it into an error with the file and line
verdict: runtime_error
message: '^controller\.m line 5: exit ends the whole program \(in Matlab too\), so the grader stopped this run: let the function return instead, at t = 0\.100 s$'
concerns: controller
