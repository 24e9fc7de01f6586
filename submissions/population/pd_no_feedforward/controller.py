import numpy as np


def controller(qd, t, qn, params):
    quad = qd[qn]

    kp = [5.0, 5.0, 9.0]
    kd = [3.5, 3.5, 5.0]
    kp_att = [150.0, 150.0, 40.0]
    kd_att = [14.0, 14.0, 7.0]

    rdd = np.zeros(3)
    for i in range(3):
        # NOTE: no acc_des term -- adding it made my diamond overshoot the corners in matlab
        rdd[i] = kd[i] * (quad['vel_des'][i] - quad['vel'][i]) + kp[i] * (quad['pos_des'][i] - quad['pos'][i])

    g = params['gravity']
    psi = quad['yaw_des']
    phi_d = (rdd[0] * np.sin(psi) - rdd[1] * np.cos(psi)) / g
    theta_d = (rdd[0] * np.cos(psi) + rdd[1] * np.sin(psi)) / g

    F = params['mass'] * (g + rdd[2])

    des = [phi_d, theta_d, psi]
    rate_des = [0.0, 0.0, quad['yawdot_des']]
    u = np.zeros(3)
    for i in range(3):
        u[i] = kp_att[i] * (des[i] - quad['euler'][i]) + kd_att[i] * (rate_des[i] - quad['omega'][i])
    M = np.matmul(params['I'], u)
    return F, M
