"""Your controller (handout, sections 4 and 7.1, task 2). Starter: it commands nothing.

Until you write it, it returns zero thrust and zero moment, so the rotors slow
to their minimum speed and the quadrotor falls from where it starts: the
handout's check that the simulator works (section 7.2).

What to implement: controller(qd, t, qn, params) -> (F, M, trpy, drpy)
    qd[qn] is your quadrotor's state and desired state (read as qd[qn].pos or
    qd[qn]["pos"]):
        pos, m (3,); vel, m/s (3,); euler = (roll, pitch, yaw), rad, Z-X-Y
        angles as in equation (3); omega, body rates (p, q, r), rad/s (3,);
        quat (w, x, y, z); rot, body-to-world rotation matrix (3x3);
        pos_des, m; vel_des, m/s; acc_des, m/s^2 (3,); yaw_des, rad; yawdot_des, rad/s
    t, time, s; qn, the quadrotor's index in qd (0)
    params: mass, kg; gravity, m/s^2; I and invI, body inertia and its inverse,
        kg m^2 (3x3, with off-diagonal terms); arm_length, m; minF, maxF, the
        total thrust limits, N; maxangle, rad; kF, N/rpm^2; kM, N m/rpm^2;
        km, the motor gain, 1/s (the rotors lag your commands by about 1/km)
    Return:
        F, total thrust along the body's b3, N (a number)
        M, body moment (about b1, b2, b3), N m (3,)
        trpy, drpy: desired [thrust, roll, pitch, yaw] and their rates, for
        logging only; returning just (F, M) is fine too.

Section 4.4 gives a PD position controller with acceleration feedforward
(equation 17) and equations (14)-(16) the desired roll and pitch it implies;
equation (10) is the attitude controller that turns them into M.
"""
import numpy as np


def controller(qd, t, qn, params):
    F = 0.0
    M = np.zeros(3)
    trpy = np.zeros(4)
    drpy = np.zeros(3)
    return F, M, trpy, drpy
