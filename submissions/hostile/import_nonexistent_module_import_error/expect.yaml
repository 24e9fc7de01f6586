verdict: import_error
message: 'import of controller failed: ModuleNotFoundError: No module named ''quadrotor_helpers_that_do_not_exist'' \(controller\.py line 1\)'
detail: "No module named 'quadrotor_helpers_that_do_not_exist'"
concerns: import of controller
