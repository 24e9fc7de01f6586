import numpy as np

# LQR on the 12-state hover model (handout section 6):
#   x = [x y z  xd yd zd  phi theta psi  p q r] (errors), u = [u1 - m g, u2]
#   xdd = g theta, ydd = -g phi, zdd = u1/m, pdot = u2x/Ixx, qdot = u2y/Iyy, rdot = u2z/Izz
# K = lqr(A, B, Q, R) computed offline (MATLAB), Bryson's rule:
#   Q = diag(1/0.05^2 x3, 1/0.3^2 x3, 1/0.2^2 x3, 1/2^2 x3), R = diag(1/0.5^2, 1/0.002^2 x2, 1/0.001^2)
# (scipy.linalg is not available on the autograder so the numbers are pasted here)
K = np.array([
    [0, 0, 10, 0, 0, 2.51, 0, 0, 0, 0, 0, 0],
    [0, -0.04, 0, 0, -0.01943, 0, 0.04084, 0, 0, 0.004628, 0, 0],
    [0.04, 0, 0, 0.01919, 0, 0, 0, 0.03972, 0, 0, 0.004408, 0],
    [0, 0, 0, 0, 0, 0, 0, 0, 0.005, 0, 0, 0.001995],
])


def controller(qd, t, qn, params):
    me = qd[qn]
    m, g = params["mass"], params["gravity"]
    psi = me["yaw_des"]

    # errors in the yaw-rotated frame, since the model was linearised at psi = 0
    Rz = np.array([[np.cos(psi), -np.sin(psi), 0],
                   [np.sin(psi), np.cos(psi), 0],
                   [0, 0, 1]])
    e_p = Rz.T @ (me["pos"] - me["pos_des"])
    e_v = Rz.T @ (me["vel"] - me["vel_des"])
    a_ff = Rz.T @ me["acc_des"]

    # angles that produce the feed-forward acceleration (from the same linear model)
    phi_ff = -a_ff[1] / g
    theta_ff = a_ff[0] / g
    e_yaw = (me["euler"][2] - psi + np.pi) % (2 * np.pi) - np.pi
    e_ang = np.array([me["euler"][0] - phi_ff, me["euler"][1] - theta_ff, e_yaw])
    e_w = me["omega"] - np.array([0, 0, me["yawdot_des"]])

    x = np.concatenate([e_p, e_v, e_ang, e_w])
    u = -K @ x

    F = m * (g + a_ff[2]) + u[0]
    M = u[1:4]
    return F, M
