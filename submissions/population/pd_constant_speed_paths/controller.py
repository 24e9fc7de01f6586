import numpy as np

gains = {'kp': np.array([6.0, 6.0, 9.0]), 'kd': np.array([4.0, 4.0, 5.5]),
         'kpa': np.array([160.0, 160.0, 45.0]), 'kda': np.array([14.0, 14.0, 8.5])}


def controller(qd, t, qn, params):
    sd = qd[qn]
    k = gains
    accel = sd.acc_des + k['kd'] * (sd.vel_des - sd.vel) + k['kp'] * (sd.pos_des - sd.pos)
    yaw_d = sd.yaw_des
    rot = np.array([[np.sin(yaw_d), -np.cos(yaw_d)], [np.cos(yaw_d), np.sin(yaw_d)]])
    roll_d, pitch_d = rot @ accel[:2] / params.gravity
    F = params.mass * (params.gravity + accel[2])
    ang_err = np.array([roll_d, pitch_d, yaw_d]) - sd.euler
    ang_err[2] = (ang_err[2] + np.pi) % (2 * np.pi) - np.pi
    M = params.I @ (k['kpa'] * ang_err + k['kda'] * (np.array([0, 0, sd.yawdot_des]) - sd.omega))
    return F, M
