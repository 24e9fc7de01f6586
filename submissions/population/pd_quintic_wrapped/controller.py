import numpy as np

# position gains (x, y, z)
KP = np.array([6.0, 6.0, 8.0])
KD = np.array([4.0, 4.0, 5.0])
# attitude gains (roll, pitch, yaw)
KP_ANG = np.array([140.0, 140.0, 40.0])
KD_ANG = np.array([13.0, 13.0, 8.0])


def wrap_to_pi(a):
    return np.arctan2(np.sin(a), np.cos(a))


def controller(qd, t, qn, params):
    s = qd[qn]
    m = params['mass']
    g = params['gravity']

    # commanded acceleration, eq. (17)
    ep = s['pos_des'] - s['pos']
    ev = s['vel_des'] - s['vel']
    acc_cmd = s['acc_des'] + KD * ev + KP * ep

    # thrust from the z row of eq. (12)
    F = m * (g + acc_cmd[2])

    # desired roll and pitch, eq. (14)
    psi_T = s['yaw_des']
    phi_des = (acc_cmd[0] * np.sin(psi_T) - acc_cmd[1] * np.cos(psi_T)) / g
    theta_des = (acc_cmd[0] * np.cos(psi_T) + acc_cmd[1] * np.sin(psi_T)) / g

    # attitude PD, eq. (10), with p_des = q_des = 0 and r_des = yawdot (15, 16)
    angle_err = np.array([phi_des, theta_des, psi_T]) - s['euler']
    angle_err[2] = wrap_to_pi(angle_err[2])   # yaw goes through +-pi on some trajectories
    rate_err = np.array([0.0, 0.0, s['yawdot_des']]) - s['omega']
    M = params['I'] @ (KP_ANG * angle_err + KD_ANG * rate_err)

    return F, M, [F, phi_des, theta_des, psi_T], [0, 0, 0]
