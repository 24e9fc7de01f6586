"""The trusted reference simulator of the KMel Nano+ quadrotor.

    from reference import nanoplus, simulate
    result = simulate(controller, circle, nanoplus(), t_final=15.0)
"""
from .loop import SimResult, Termination, fly, simulate
from .pilot import LocalPilot, PilotFault
from .vehicle import VehicleParams, nanoplus

__all__ = ["nanoplus", "simulate", "fly", "SimResult", "Termination", "VehicleParams",
           "LocalPilot", "PilotFault"]
