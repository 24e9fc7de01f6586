verdict: import_error
message: 'import of controller failed: SyntaxError at line 3'
detail: 'SyntaxError'
concerns: import of controller
