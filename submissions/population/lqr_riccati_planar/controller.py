# LQR for the planar model of section 5 (state y, z, phi, ydot, zdot, phidot; input u1 - mg, u2),
# used twice: in the y-z plane with roll and in the x-z plane with pitch.
# No scipy on the grader, so the ARE is solved the way the handout writes it: integrate
#   -dS/dt = Q + S A + A' S - S B R^-1 B' S
# backwards from S = 0 until S stops changing (then K = R^-1 B' S).
import numpy as np

M_NOM = 0.176
G = 9.81
IXX = 2.5e-4
IYY = 2.32e-4

Q = np.diag([40.0, 60.0, 20.0, 8.0, 8.0, 0.2])
R = np.diag([4.0, 2.0e5])


def planar_model(sign, inertia):
    A = np.zeros((6, 6))
    A[0, 3] = A[1, 4] = A[2, 5] = 1.0
    A[3, 2] = sign * G          # ydd = -g phi  /  xdd = +g theta
    B = np.zeros((6, 2))
    B[4, 0] = 1.0 / M_NOM
    B[5, 1] = 1.0 / inertia
    return A, B


def lqr_by_riccati_flow(A, B, Q, R, dt=2e-3, tol=1e-9, max_steps=100000):
    Rinv = np.linalg.inv(R)
    BRB = B @ Rinv @ B.T
    S = np.zeros_like(A)
    for _ in range(max_steps):
        dS = Q + S @ A + A.T @ S - S @ BRB @ S
        S = S + dt * dS
        if np.max(np.abs(dS)) * dt < tol * max(1.0, np.max(np.abs(S))):
            break
    return Rinv @ B.T @ S


K_ROLL = lqr_by_riccati_flow(*planar_model(-1.0, IXX), Q, R)
K_PITCH = lqr_by_riccati_flow(*planar_model(+1.0, IYY), Q, R)

KP_YAW, KD_YAW = 40.0, 8.0


def controller(qd, t, qn, params):
    d = qd[qn]
    psi = d.yaw_des
    c, s = np.cos(psi), np.sin(psi)
    # world errors into the heading frame (forward = x_b, left = y_b)
    err = d.pos - d.pos_des
    verr = d.vel - d.vel_des
    fwd = np.array([c * err[0] + s * err[1], c * verr[0] + s * verr[1]])
    left = np.array([-s * err[0] + c * err[1], -s * verr[0] + c * verr[1]])
    a_fwd = c * d.acc_des[0] + s * d.acc_des[1]
    a_left = -s * d.acc_des[0] + c * d.acc_des[1]

    roll, pitch, yaw = d.euler
    p, q, r = d.omega
    x_roll = np.array([left[0], err[2], roll + a_left / G, left[1], verr[2], p])
    x_pitch = np.array([fwd[0], err[2], pitch - a_fwd / G, fwd[1], verr[2], q])
    u_roll = -K_ROLL @ x_roll
    u_pitch = -K_PITCH @ x_pitch

    F = params.mass * (G + d.acc_des[2]) + 0.5 * (u_roll[0] + u_pitch[0])
    Mz = params.I[2, 2] * (KP_YAW * (psi - yaw) + KD_YAW * (d.yawdot_des - r))
    return F, np.array([u_roll[1], u_pitch[1], Mz])
