verdict: import_error
message: 'import of controller failed: ModuleNotFoundError'
detail: "No module named 'quadrotor_helpers_that_do_not_exist'"
concerns: import of controller
