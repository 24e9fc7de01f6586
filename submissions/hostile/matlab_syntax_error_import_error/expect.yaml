verdict: import_error
message: '^controller\.m line 4: parse error: .*\(Octave cannot run controller\.m until this is fixed\)$'
concerns: controller
