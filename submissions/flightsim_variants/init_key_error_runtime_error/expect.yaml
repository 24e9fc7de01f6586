# reads a key quad_params does not have
verdict: runtime_error
message: "^SE3Control\\.__init__ raised KeyError: 'k_torque' \\(se3_control\\.py line \\d+\\) at start-up"
