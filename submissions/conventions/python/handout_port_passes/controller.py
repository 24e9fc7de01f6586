import numpy as np


def controller(qd, t, qn, params):
    # ported from controller.m. qd is one quad so just index it directly
    pos = qd['pos']
    vel = qd['vel']
    euler = qd['euler']
    omega = qd['omega']
    pos_des = qd['pos_des']
    vel_des = qd['vel_des']
    acc_des = qd['acc_des']
    yaw_des = qd['yaw_des']
    yawdot_des = qd['yawdot_des']

    g = params['grav']
    m = params['mass']

    # gains (tuned by hand)
    kp = np.array([7.0, 7.0, 10.0])
    kd = np.array([4.5, 4.5, 6.0])
    kp_ang = np.array([150.0, 150.0, 40.0])
    kd_ang = np.array([14.0, 14.0, 8.0])

    # eq 17
    r_ddot_des = acc_des + kd * (vel_des - vel) + kp * (pos_des - pos)

    F = m * (g + r_ddot_des[2])

    # eq 14-16
    psi = yaw_des
    phi_des = (r_ddot_des[0] * np.sin(psi) - r_ddot_des[1] * np.cos(psi)) / g
    theta_des = (r_ddot_des[0] * np.cos(psi) + r_ddot_des[1] * np.sin(psi)) / g

    euler_des = np.array([phi_des, theta_des, psi])
    omega_des = np.array([0, 0, yawdot_des])
    e = euler_des - euler
    e[2] = (e[2] + np.pi) % (2 * np.pi) - np.pi   # wrap yaw error

    # eq 10
    M = params['I'] @ (kp_ang * e + kd_ang * (omega_des - omega))

    trpy = [F, phi_des, theta_des, psi]
    drpy = [0, 0, 0, 0]
    return F, M, trpy, drpy
