# controller.m ported to python
from numpy import *


def controller(qd, t, qn, params):
    # =================== Your code goes here ===================
    # position controller params
    Kp = diag([14, 14, 16])
    Kd = diag([6, 6, 7])

    # attitude controller params
    KpM = diag([250, 250, 60])
    KdM = diag([20, 20, 10])

    pos = qd[qn].pos.reshape(3, 1)
    vel = qd[qn].vel.reshape(3, 1)
    pos_des = qd[qn].pos_des.reshape(3, 1)
    vel_des = qd[qn].vel_des.reshape(3, 1)
    acc_des = qd[qn].acc_des.reshape(3, 1)
    euler = qd[qn].euler.reshape(3, 1)
    omega = qd[qn].omega.reshape(3, 1)
    yaw_des = qd[qn].yaw_des
    yawdot_des = qd[qn].yawdot_des

    # desired acceleration
    r_ddot_des = acc_des + dot(Kd, vel_des - vel) + dot(Kp, pos_des - pos)

    # Thrust
    F = params.mass * (params.grav + r_ddot_des[2, 0])

    # desired roll pitch
    phi_des = 1 / params.grav * (r_ddot_des[0, 0] * sin(yaw_des) - r_ddot_des[1, 0] * cos(yaw_des))
    theta_des = 1 / params.grav * (r_ddot_des[0, 0] * cos(yaw_des) + r_ddot_des[1, 0] * sin(yaw_des))
    psi_des = yaw_des

    euler_des = array([[phi_des], [theta_des], [psi_des]])
    omega_des = array([[0], [0], [yawdot_des]])

    # Moment
    M = dot(params.I, dot(KpM, euler_des - euler) + dot(KdM, omega_des - omega))
    # =================== Your code ends here ===================

    # Output trpy and drpy as in hardware
    trpy = [F, phi_des, theta_des, psi_des]
    drpy = [0, 0, 0, 0]

    return F, M, trpy, drpy
