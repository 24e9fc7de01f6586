"""A small hover controller shared by the hostile corpus (copied next to each case by the test).

Inputs: qd, qn, params as in the student API. Outputs: F, N; M, N m (3,).
"""
import numpy as np


def hover_command(qd, qn, params):
    q = qd[qn]
    acc = q.acc_des + 8.0 * (q.pos_des - q.pos) + 4.0 * (q.vel_des - q.vel)
    F = params.mass * (params.gravity + acc[2])
    s, c = np.sin(q.yaw_des), np.cos(q.yaw_des)
    roll_des = (acc[0] * s - acc[1] * c) / params.gravity
    pitch_des = (acc[0] * c + acc[1] * s) / params.gravity
    angle_error = np.array([roll_des, pitch_des, q.yaw_des]) - q.euler
    M = params.I @ (200.0 * angle_error - 30.0 * q.omega)
    return F, M
