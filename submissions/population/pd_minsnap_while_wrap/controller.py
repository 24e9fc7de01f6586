"""MEAM 620 P1 phase 2 - controller (python version)"""
import math

import numpy as np

Kp_pos = np.diag([7.5, 7.5, 9.0])
Kd_pos = np.diag([4.2, 4.2, 5.5])
Kp_att = np.diag([170.0, 170.0, 50.0])
Kd_att = np.diag([15.0, 15.0, 9.0])


def angle_diff(a, b):
    d = a - b
    while d > math.pi:
        d = d - 2 * math.pi
    while d < -math.pi:
        d = d + 2 * math.pi
    return d


def controller(qd, t, qn, params):
    st = qd[qn]
    mass, grav = params.mass, params.gravity

    r_dd = st.acc_des + Kd_pos @ (st.vel_des - st.vel) + Kp_pos @ (st.pos_des - st.pos)

    yaw_T = st.yaw_des
    roll_des = (r_dd[0] * math.sin(yaw_T) - r_dd[1] * math.cos(yaw_T)) / grav
    pitch_des = (r_dd[0] * math.cos(yaw_T) + r_dd[1] * math.sin(yaw_T)) / grav

    roll, pitch, yaw = st.euler
    # the linear law gives m (g + r3dd) along the vertical; divide by cos's so the vertical part is right
    F = mass * (grav + r_dd[2]) / (math.cos(roll) * math.cos(pitch))

    e_ang = np.array([roll_des - roll, pitch_des - pitch, angle_diff(yaw_T, yaw)])
    e_rate = np.array([0.0, 0.0, st.yawdot_des]) - st.omega
    M = params.I @ (Kp_att @ e_ang + Kd_att @ e_rate)
    return F, M, [F, roll_des, pitch_des, yaw_T], [0, 0, 0]
