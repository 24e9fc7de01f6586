"""The instructor's controller: geometric (SO(3)) tracking with feedforward, tuned for motor lag.

Outer loop (handout, section 4.4, eq. 17): the commanded acceleration is the
desired one plus PD feedback on position and velocity error; with gravity it
gives the force vector the rotors must produce, F_vec = m (a_cmd + g a3).
The thrust is its component along the body's b3, and the desired attitude
points b3 along F_vec with the desired yaw (Lee, Leok and McClamroch's
geometric controller, which has no small-angle assumption).

Inner loop: PD on the rotation error e_R = 1/2 vee(Rd^T R - R^T Rd) and on the
body-rate error, plus the gyroscopic term w x I w, with the full inertia
matrix. The desired body rate and angular acceleration are the finite
differences of the desired attitude from one call to the next (the loop calls
the controller at a fixed rate), so the attitude loop leads instead of lags.

Motor lag: the rotors follow their commands with d(w)/dt = km (w_des - w),
km = 20 1/s. PD on a double integrator behind such a lag has the closed-loop
polynomial s^3 + km s^2 + km kd s + km kp, stable only for kp < km kd; the
attitude gains below put its poles near -12 and -4 +/- 11j (with ideal
motors the same gains are a well-damped 11 rad/s loop). Part of the lag is
cancelled by commanding a little ahead: the moment sent is the wanted one
plus LEAD seconds of its rate of change.

Student API: controller(qd, t, qn, params) -> (F, M, trpy, drpy)
    qd[qn]: pos, m; vel, m/s; euler (roll, pitch, yaw), rad; omega, rad/s (body);
            rot (3x3, body to world); pos_des, vel_des, acc_des; yaw_des, rad; yawdot_des, rad/s
    params: mass, kg; gravity, m/s^2; I, kg m^2 (3x3); maxangle, rad; ...
    F, total thrust, N; M, body moment, N m (3,); trpy = [F, roll, pitch, yaw]
    desired (N, rad); drpy, their rates (here zeros).
Imports only numpy and math.
"""
import math

import numpy as np

KP_POS = np.array([6.0, 6.0, 8.0])      # 1/s^2
KD_POS = np.array([4.5, 4.5, 5.0])      # 1/s
KP_ATT = np.array([160.0, 160.0, 60.0])  # 1/s^2
KD_ATT = np.array([16.0, 16.0, 10.0])    # 1/s
MAX_TILT = math.radians(60.0)            # rad, a bound on the commanded tilt

_memory = {}  # per-run state between calls: the previous call's time, desired attitude and rates


def _param(params, name):
    try:
        return params[name]
    except (KeyError, TypeError):
        return getattr(params, name)


def _vee(S):
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def _log_rotation(R):
    """Rotation vector (rad) of a rotation matrix close to the identity."""
    c = max(-1.0, min(1.0, 0.5 * (np.trace(R) - 1.0)))
    angle = math.acos(c)
    v = _vee(R - R.T)
    if angle < 1e-9:
        return 0.5 * v
    return v * (angle / (2.0 * math.sin(angle)))


def _cross(a, b):
    """a x b for 3-vectors; numpy's cross costs several times more at this size."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _desired_attitude(force, yaw):
    """Body-to-world rotation with b3 along force and heading yaw (rad)."""
    b3 = force / np.linalg.norm(force)
    b1c = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    b2 = _cross(b3, b1c)
    b2 /= np.linalg.norm(b2)
    b1 = _cross(b2, b3)
    return np.array([b1, b2, b3]).T


def _limit_tilt(force, max_tilt):
    """Force vector (N) with its angle from vertical limited to max_tilt (rad), keeping its height."""
    horizontal = math.hypot(force[0], force[1])
    vertical = max(force[2], 1e-6)
    limit = vertical * math.tan(max_tilt)
    if horizontal > limit:
        force = np.array([force[0] * limit / horizontal, force[1] * limit / horizontal, vertical])
    return force


def controller(qd, t, qn, params):
    """Thrust F (N) and body moment M (N m) at time t (s); see the module docstring."""
    q = qd[qn]
    m = float(_param(params, "mass"))
    g = float(_param(params, "gravity"))
    inertia = np.array(_param(params, "I"), dtype=float)
    pos, vel = np.asarray(q["pos"], float), np.asarray(q["vel"], float)
    omega = np.asarray(q["omega"], float)
    R = np.asarray(q["rot"], float)

    # outer loop: the force the rotors should produce
    acc_cmd = (np.asarray(q["acc_des"], float) - KP_POS * (pos - np.asarray(q["pos_des"], float))
               - KD_POS * (vel - np.asarray(q["vel_des"], float)))
    force = _limit_tilt(m * (acc_cmd + np.array([0.0, 0.0, g])), MAX_TILT)
    F = float(force @ R[:, 2])
    Rd = _desired_attitude(force, float(q["yaw_des"]))

    # Desired body rate and angular acceleration: finite differences, between calls, of
    # the attitude the desired trajectory alone asks for (its acceleration and yaw).
    # Differencing only the feedforward keeps feedback out of them: they stay smooth.
    R_ff = _desired_attitude(m * (np.asarray(q["acc_des"], float) + np.array([0.0, 0.0, g])),
                             float(q["yaw_des"]))
    last = _memory.get("t")
    if last is None or not (t > last) or t - last > 0.1:
        _memory.clear()  # a new run (or a gap): start the differences afresh
        omega_d, alpha_d = np.zeros(3), np.zeros(3)
    else:
        dt = t - last
        omega_d = _log_rotation(_memory["R_ff"].T @ R_ff) / dt
        alpha_d = (omega_d - _memory["omega_d"]) / dt if "omega_d" in _memory else np.zeros(3)

    # inner loop: attitude and rate errors in the body frame
    e_R = 0.5 * _vee(Rd.T @ R - R.T @ Rd)
    rates_d = R.T @ R_ff @ omega_d
    e_w = omega - rates_d
    M = inertia @ (-KP_ATT * e_R - KD_ATT * e_w + R.T @ R_ff @ alpha_d) + _cross(omega, inertia @ omega)
    # cancel the motor lag's pole: send the wanted command plus 1/km seconds of its rate
    if "M" in _memory:
        lead = 1.0 / float(_param(params, "km")) / (t - last)
        M_sent = M + lead * (M - _memory["M"])
        F_sent = F + lead * (F - _memory["F"])
    else:
        M_sent, F_sent = M, F
    _memory.update(t=t, R_ff=R_ff, omega_d=omega_d, M=M, F=F)

    roll_d = math.asin(max(-1.0, min(1.0, Rd[2, 1])))
    pitch_d = math.atan2(-Rd[2, 0], Rd[2, 2])
    trpy = [F, roll_d, pitch_d, float(q["yaw_des"])]
    return F_sent, M_sent, trpy, [0.0, 0.0, 0.0]
