import numpy as np
from scipy.spatial.transform import Rotation


class SE3Control(object):
    """ """
    def __init__(self, quad_params):
        self.mass            = quad_params['mass'] # kg
        self.Ixx             = quad_params['Ixx']  # kg*m^2
        self.Iyy             = quad_params['Iyy']  # kg*m^2
        self.Izz             = quad_params['Izz']  # kg*m^2
        self.arm_length      = quad_params['arm_length'] # meters
        self.rotor_speed_min = quad_params['rotor_speed_min'] # rad/s
        self.rotor_speed_max = quad_params['rotor_speed_max'] # rad/s
        self.k_thrust        = quad_params['k_thrust'] # N/(rad/s)**2
        self.k_drag          = quad_params['k_drag']   # Nm/(rad/s)**2
        self.inertia = np.diag(np.array([self.Ixx, self.Iyy, self.Izz])) # kg*m^2
        self.g = 9.81 # m/s^2
        #GAINS
        self.Kp = np.diag([7, 7, 16])
        self.Kd = np.diag([4.5, 4.5, 8])
        self.KR = np.diag([500, 500, 60])
        self.Kw = np.diag([45, 45, 15])
        L = self.arm_length
        g = self.k_drag/self.k_thrust
        self.A = np.array([[1, 1, 1, 1], [0, L, 0, -L], [-L, 0, L, 0], [g, -g, g, -g]])

    def update(self, t, state, flat_output):
        cmd_motor_speeds = np.zeros((4,))
        cmd_thrust = 0
        cmd_moment = np.zeros((3,))
        cmd_q = np.zeros((4,))

        r_ddot_des = flat_output['x_ddot'] - self.Kd @ (state['v'] - flat_output['x_dot']) - self.Kp @ (state['x'] - flat_output['x'])
        F_des = self.mass*r_ddot_des + np.array([0, 0, self.mass*self.g])
        R = Rotation.from_quat(state['q']).as_matrix()
        b3 = R @ np.array([0, 0, 1])
        u1 = b3 @ F_des

        b3_des = F_des/np.linalg.norm(F_des)
        a_psi = np.array([np.cos(flat_output['yaw']), np.sin(flat_output['yaw']), 0])
        b2_des = np.cross(b3_des, a_psi)/np.linalg.norm(np.cross(b3_des, a_psi))
        R_des = np.array([np.cross(b2_des, b3_des), b2_des, b3_des]).T
        eR = 0.5*(R_des.T @ R - R.T @ R_des)
        eR = np.array([eR[2, 1], eR[0, 2], eR[1, 0]])
        ew = state['w'] - np.zeros(3)
        u2 = self.inertia @ (-self.KR @ eR - self.Kw @ ew)

        F = np.linalg.inv(self.A) @ np.array([u1, u2[0], u2[1], u2[2]])
        cmd_motor_speeds = np.sign(F)*np.sqrt(np.abs(F)/self.k_thrust)
        cmd_motor_speeds = np.clip(cmd_motor_speeds, self.rotor_speed_min, self.rotor_speed_max)
        cmd_thrust = u1
        cmd_moment = u2
        cmd_q = Rotation.from_matrix(R_des).as_quat()

        cmd_motor_speeds = cmd_motor_speeds[0:3]
        control_input = {'cmd_motor_speeds':cmd_motor_speeds,
                         'cmd_thrust':cmd_thrust,
                         'cmd_moment':cmd_moment,
                         'cmd_q':cmd_q}
        return control_input
