import numpy as np

# constants (nanoplus)
m = 0.176
g = 9.8
I = np.diag([2.5e-4, 2.32e-4, 3.73e-4])

kp = np.array([6.5, 6.5, 8.0])
kd = np.array([4.0, 4.0, 5.0])
kpr = np.array([150.0, 150.0, 45.0])
kdr = np.array([14.0, 14.0, 8.0])


def controller(qd, t, qn, params):
    ep = qd[qn]['pos_des'] - qd[qn]['pos']
    ev = qd[qn]['vel_des'] - qd[qn]['vel']
    rdd = qd[qn]['acc_des'] + kd * ev + kp * ep

    yaw = qd[qn]['yaw_des']
    roll_c = (rdd[0] * np.sin(yaw) - rdd[1] * np.cos(yaw)) / g
    pitch_c = (rdd[0] * np.cos(yaw) + rdd[1] * np.sin(yaw)) / g

    F = m * g + m * rdd[2]
    err = np.array([roll_c, pitch_c, yaw]) - qd[qn]['euler']
    err[2] = np.arctan2(np.sin(err[2]), np.cos(err[2]))
    M = I.dot(kpr * err + kdr * (np.array([0, 0, qd[qn]['yawdot_des']]) - qd[qn]['omega']))
    return F, M
