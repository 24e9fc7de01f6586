"""The answer key's geometric (SE(3)) controller for the course's Crazyflie.

Position loop: a desired force F_des = m (x_ddot_des - Kd e_v - Kp e_x) + m g z; thrust is its
projection on the body z axis; the desired attitude points the body z along F_des with the
desired yaw. Attitude loop: moments I (-K_R e_R - K_w e_w) plus the gyroscopic term, on the
rotation error e_R = vee(R_des^T R - R^T R_des) / 2. The rotor speeds come from inverting the
vehicle's own mixing matrix.
"""
import numpy as np


def _rotation(q):
    """Body-to-world rotation of a unit quaternion (i, j, k, w)."""
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _quaternion(R):
    """(i, j, k, w) of a rotation matrix (for cmd_q, which only plots use)."""
    w = np.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = np.copysign(np.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = np.copysign(np.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = np.copysign(np.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return np.array([x, y, z, w])


class SE3Control(object):
    """Geometric tracking controller. quad_params: the course's Crazyflie dictionary."""

    def __init__(self, quad_params):
        self.mass = quad_params['mass']
        self.inertia = np.diag([quad_params['Ixx'], quad_params['Iyy'], quad_params['Izz']])
        self.rotor_speed_min = quad_params['rotor_speed_min']
        self.rotor_speed_max = quad_params['rotor_speed_max']
        self.k_thrust = quad_params['k_thrust']
        self.g = 9.81
        k = quad_params['k_drag'] / quad_params['k_thrust']
        L = quad_params['arm_length']
        to_TM = np.array([[1, 1, 1, 1], [0, L, 0, -L], [-L, 0, L, 0], [k, -k, k, -k]])
        self.from_TM = np.linalg.inv(to_TM)
        self.Kp = np.diag([6.5, 6.5, 15.0])    # 1/s^2
        self.Kd = np.diag([4.0, 4.0, 9.0])     # 1/s
        self.K_R = 544.0                       # 1/s^2, per unit of inertia
        self.K_w = 46.6                        # 1/s

    def update(self, t, state, flat_output):
        e_x = state['x'] - flat_output['x']
        e_v = state['v'] - flat_output['x_dot']
        F_des = self.mass * (flat_output['x_ddot'] - self.Kd @ e_v - self.Kp @ e_x + np.array([0, 0, self.g]))

        R = _rotation(state['q'])
        u1 = F_des @ R[:, 2]

        b3 = F_des / np.linalg.norm(F_des)
        yaw = flat_output['yaw']
        a_psi = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        b2 = np.cross(b3, a_psi)
        b2 = b2 / np.linalg.norm(b2)
        R_des = np.column_stack([np.cross(b2, b3), b2, b3])

        S = R_des.T @ R - R.T @ R_des
        e_R = 0.5 * np.array([S[2, 1], S[0, 2], S[1, 0]])
        e_w = state['w'] - np.array([0.0, 0.0, flat_output['yaw_dot']])
        w = state['w']
        u2 = self.inertia @ (-self.K_R * e_R - self.K_w * e_w) + np.cross(w, self.inertia @ w)

        thrusts = self.from_TM @ np.concatenate([[u1], u2])
        speeds = np.sign(thrusts) * np.sqrt(np.abs(thrusts) / self.k_thrust)
        speeds = np.clip(speeds, self.rotor_speed_min, self.rotor_speed_max)
        return {'cmd_motor_speeds': speeds, 'cmd_thrust': u1, 'cmd_moment': u2, 'cmd_q': _quaternion(R_des)}
