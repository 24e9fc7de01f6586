"""quadgrader: grades quadrotor controllers and trajectories against YAML scenarios."""
__version__ = "0.1.0"
