"""Your geometric controller for the Crazyflie: write update().

The grader builds SE3Control(quad_params) once per flight and calls update(t, state, flat_output)
every 2 ms. Until you write it, the motors stay off and the quadrotor falls.
"""
import numpy as np


class SE3Control(object):
    """quad_params: mass (kg), Ixx, Iyy, Izz (kg m^2), arm_length (m), rotor_speed_min and
    rotor_speed_max (rad/s), k_thrust (N/(rad/s)^2), k_drag (N m/(rad/s)^2)."""

    def __init__(self, quad_params):
        self.mass = quad_params['mass']
        self.Ixx = quad_params['Ixx']
        self.Iyy = quad_params['Iyy']
        self.Izz = quad_params['Izz']
        self.arm_length = quad_params['arm_length']
        self.rotor_speed_min = quad_params['rotor_speed_min']
        self.rotor_speed_max = quad_params['rotor_speed_max']
        self.k_thrust = quad_params['k_thrust']
        self.k_drag = quad_params['k_drag']
        self.g = 9.81

    def update(self, t, state, flat_output):
        """state: x (m), v (m/s), q (i, j, k, w), w (rad/s); flat_output: x, x_dot, x_ddot, x_dddot,
        x_ddddot, yaw, yaw_dot. Returns cmd_motor_speeds (4, rad/s), cmd_thrust (N), cmd_moment (3, N m)
        and cmd_q (4, i, j, k, w)."""
        cmd_motor_speeds = np.zeros((4,))
        cmd_thrust = 0
        cmd_moment = np.zeros((3,))
        cmd_q = np.zeros((4,))
        return {'cmd_motor_speeds': cmd_motor_speeds, 'cmd_thrust': cmd_thrust,
                'cmd_moment': cmd_moment, 'cmd_q': cmd_q}
