import numpy as np


def controller(qd, t, qn, params):
    s = qd[qn]
    a = s['acc_des'] + params['Kd'] * (s['vel_des'] - s['vel']) + params['Kp'] * (s['pos_des'] - s['pos'])
    g = params['grav']
    F = params['mass'] * (g + a[2])
    yaw = s['yaw_des']
    phi = (a[0] * np.sin(yaw) - a[1] * np.cos(yaw)) / g
    theta = (a[0] * np.cos(yaw) + a[1] * np.sin(yaw)) / g
    # clamp to maxangle from nanoplus
    phi = np.clip(phi, -params['maxangle'], params['maxangle'])
    theta = np.clip(theta, -params['maxangle'], params['maxangle'])
    e = np.array([phi, theta, yaw]) - s['euler']
    e[2] = np.arctan2(np.sin(e[2]), np.cos(e[2]))
    M = params['I'] @ (params['Kp_att'] * e + params['Kd_att'] * (np.array([0, 0, s['yawdot_des']]) - s['omega']))
    return F, M, [0, 0, 0, 0], [0, 0, 0]
