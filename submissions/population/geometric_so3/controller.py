"""Nonlinear controller on SO(3) (Lee, Leok, McClamroch 2010) instead of the small-angle PD.

thrust  f = (m g e3 + m a_cmd) . R e3
moment  M = -kR e_R - kW e_W + W x J W,  e_R = 0.5 vee(Rd^T R - R^T Rd), e_W = W (desired rate 0)
"""
import numpy as np

kx = np.array([7.0, 7.0, 9.0])
kv = np.array([4.5, 4.5, 5.0])
kR = np.array([0.035, 0.035, 0.012])     # N m / rad
kW = np.array([0.0034, 0.0034, 0.0025])  # N m s / rad


def hat(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def vee(S):
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def controller(qd, t, qn, params):
    st = qd[qn]
    m = params['mass']
    g = params['gravity']
    J = params['I']
    R = st['rot']
    W = st['omega']

    a_cmd = st['acc_des'] - kx * (st['pos'] - st['pos_des']) - kv * (st['vel'] - st['vel_des'])
    f_vec = m * (a_cmd + np.array([0, 0, g]))
    f = f_vec @ R[:, 2]

    b3d = f_vec / np.linalg.norm(f_vec)
    b1c = np.array([np.cos(st['yaw_des']), np.sin(st['yaw_des']), 0.0])
    b2d = np.cross(b3d, b1c)
    b2d = b2d / np.linalg.norm(b2d)
    Rd = np.column_stack([np.cross(b2d, b3d), b2d, b3d])

    eR = 0.5 * vee(Rd.T @ R - R.T @ Rd)
    eW = W - R.T @ Rd @ np.array([0, 0, st['yawdot_des']])
    M = -kR * eR - kW * eW + np.cross(W, J @ W)
    return f, M
