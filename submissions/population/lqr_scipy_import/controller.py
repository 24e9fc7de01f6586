import numpy as np
from scipy.linalg import solve_continuous_are   # works on my laptop


def hover_model(m, g, I):
    Z, E = np.zeros((3, 3)), np.eye(3)
    gravity_tilt = np.array([[0, g, 0], [-g, 0, 0], [0, 0, 0]])   # xdd = g theta, ydd = -g phi
    A = np.block([[Z, E, Z, Z], [Z, Z, gravity_tilt, Z], [Z, Z, Z, E], [Z, Z, Z, Z]])
    B = np.zeros((12, 4))
    B[5, 0] = 1 / m
    B[9:12, 1:4] = np.linalg.inv(I)
    return A, B


A, B = hover_model(0.176, 9.81, np.diag([2.5e-4, 2.32e-4, 3.73e-4]))
Qw = np.diag([300, 300, 400, 10, 10, 10, 20, 20, 20, 0.1, 0.1, 0.1])
Rw = np.diag([5, 2e5, 2e5, 5e5])
P = solve_continuous_are(A, B, Qw, Rw)
K = np.linalg.inv(Rw) @ B.T @ P


def controller(qd, t, qn, params):
    s = qd[qn]
    x = np.hstack([s.pos - s.pos_des, s.vel - s.vel_des,
                   s.euler - np.array([0, 0, s.yaw_des]), s.omega - np.array([0, 0, s.yawdot_des])])
    u = -K @ x
    return params.mass * params.gravity + u[0], u[1:]
