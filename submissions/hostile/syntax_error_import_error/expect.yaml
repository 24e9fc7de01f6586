verdict: import_error
message: 'import of controller failed: SyntaxError: expected '':'' \(controller\.py line 3\)'
detail: 'SyntaxError'
concerns: import of controller
