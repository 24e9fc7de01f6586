import numpy as np
from scipy.spatial.transform import Rotation


class SE3Control(object):
    """geometric"""
    def __init__(self, quad_params):
        self.mass = quad_params['mass']
        self.inertia = np.diag(np.array([quad_params['Ixx'], quad_params['Iyy'], quad_params['Izz']]))
        self.rotor_speed_min = quad_params['rotor_speed_min']
        self.rotor_speed_max = quad_params['rotor_speed_max']
        self.k_thrust = quad_params['k_thrust']
        self.k_drag = quad_params['k_drag']
        self.arm_length = quad_params['arm_length']
        self.g = 9.81
        # gains
        self.Kp = np.diag([7, 7, 16])
        self.Kd = np.diag([4.5, 4.5, 8])
        self.KR = np.diag([500, 500, 80])
        self.Kw = np.diag([45, 45, 15])
        L = self.arm_length
        gam = self.k_drag / self.k_thrust
        self.mix = np.linalg.inv(np.array([[1, 1, 1, 1], [0, L, 0, -L], [-L, 0, L, 0], [gam, -gam, gam, -gam]]))

    def update(self, t, state, flat_output):
        ex = state['x'] - flat_output['x']
        ev = state['v'] - flat_output['x_dot']
        F_des = self.mass * (flat_output['x_ddot'] - self.Kd @ ev - self.Kp @ ex) + np.array([0, 0, self.mass * self.g])
        R = Rotation.from_quat(state['q']).as_matrix()
        b3 = R[:, 2]
        u1 = np.dot(b3, F_des)
        b3d = F_des / np.linalg.norm(F_des)
        yaw = flat_output['yaw']
        a = np.array([np.cos(yaw), np.sin(yaw), 0])
        b2d = np.cross(b3d, a)
        b2d = b2d / np.linalg.norm(b2d)
        Rd = np.vstack((np.cross(b2d, b3d), b2d, b3d)).T
        S = 0.5 * (Rd.T @ R - R.T @ Rd)
        eR = np.array([S[2, 1], S[0, 2], S[1, 0]])
        ew = state['w']
        u2 = self.inertia @ (-self.KR @ eR - self.Kw @ ew)
        f = self.mix @ np.array([u1, u2[0], u2[1], u2[2]])
        f = np.maximum(f, 0)
        cmd_motor_speeds = np.sqrt(f / self.k_thrust)
        cmd_motor_speeds = np.clip(cmd_motor_speeds, self.rotor_speed_min, self.rotor_speed_max)
        return {'cmd_motor_speeds': cmd_motor_speeds, 'cmd_thrust': u1, 'cmd_moment': u2,
                'cmd_q': Rotation.from_matrix(Rd).as_quat()}
