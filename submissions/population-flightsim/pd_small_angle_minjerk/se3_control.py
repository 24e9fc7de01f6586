import numpy as np
from scipy.spatial.transform import Rotation


class SE3Control(object):
    """small angle PD (hover linearisation), not the full SE3 one"""
    def __init__(self, quad_params):
        self.m = quad_params['mass']
        self.I = np.diag([quad_params['Ixx'], quad_params['Iyy'], quad_params['Izz']])
        self.k = quad_params['k_thrust']
        self.wmin = quad_params['rotor_speed_min']
        self.wmax = quad_params['rotor_speed_max']
        L = quad_params['arm_length']
        g = quad_params['k_drag'] / quad_params['k_thrust']
        self.A = np.array([[1, 1, 1, 1], [0, L, 0, -L], [-L, 0, L, 0], [g, -g, g, -g]])
        self.kp = np.array([6.0, 6.0, 12.0])
        self.kd = np.array([4.0, 4.0, 7.0])
        self.kp_att = np.array([400.0, 400.0, 60.0])
        self.kd_att = np.array([40.0, 40.0, 15.0])

    def update(self, t, state, flat_output):
        acc = flat_output['x_ddot'] + self.kd * (flat_output['x_dot'] - state['v']) + self.kp * (flat_output['x'] - state['x'])
        psi = flat_output['yaw']
        phi_des = (acc[0] * np.sin(psi) - acc[1] * np.cos(psi)) / 9.81
        theta_des = (acc[0] * np.cos(psi) + acc[1] * np.sin(psi)) / 9.81
        u1 = self.m * (9.81 + acc[2])
        R = Rotation.from_quat(state['q']).as_matrix()
        # small angles: roll and pitch from the rotation matrix (ZXY), yaw too
        phi = np.arcsin(R[2, 1])
        theta = np.arctan2(-R[2, 0], R[2, 2])
        yaw = np.arctan2(-R[0, 1], R[1, 1])
        err = np.array([phi_des - phi, theta_des - theta, psi - yaw])
        u2 = self.I @ (self.kp_att * err - self.kd_att * state['w'])
        F = np.linalg.solve(self.A, np.array([u1, u2[0], u2[1], u2[2]]))
        F[F < 0] = 0
        w = np.clip(np.sqrt(F / self.k), self.wmin, self.wmax)
        return {'cmd_motor_speeds': w, 'cmd_thrust': u1, 'cmd_moment': u2, 'cmd_q': np.array([0, 0, 0, 1])}
