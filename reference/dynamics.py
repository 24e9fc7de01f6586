"""Rigid-body dynamics of the Nano+ with rotor limits and first-order motor lag.

State s (17 floats, a Python list):
    s[0:3]   pos, world position of the centre of mass, m
    s[3:6]   vel, world velocity, m/s
    s[6:10]  quat, attitude (w, x, y, z), body to world, unit
    s[10:13] omega, body angular velocity (p, q, r), rad/s
    s[13:17] rotor speeds (omega_1..omega_4), rpm

Equations (handout, section 3):
    m  dv/dt = -m g a3 + R b3 (F1 + F2 + F3 + F4),      Fi = kF wi^2
    I  dw/dt = M - w x (I w),                          M from equation (7), Mi = kM wi^2
    dq/dt    = 1/2 q (x) (0, w)
    dwi/dt   = km (wi_des - wi)       (first-order motors), or wi = wi_des (ideal)

The full inertia matrix is used, off-diagonal terms included. The rotors' own
gyroscopic torque is not modelled: the handout gives no rotor inertia.

Everything runs on plain Python floats: at this size (17 states) that is several
times faster than numpy, whose per-call overhead dominates small arrays.
"""
from __future__ import annotations

import math

from .vehicle import VehicleParams

STATE_SIZE = 17
FIRST_ORDER, IDEAL = "first_order", "ideal"
MOTOR_MODELS = (FIRST_ORDER, IDEAL)
PER_ROTOR, COURSE = "per_rotor", "course"
THRUST_LIMITS = (PER_ROTOR, COURSE)


class NanoplusDynamics:
    """The vehicle's equations of motion and its fixed-step RK4 integrator.

    Inputs: params, a VehicleParams; motors, "first_order" or "ideal".
    """

    def __init__(self, params: VehicleParams, motors: str = FIRST_ORDER):
        if motors not in MOTOR_MODELS:
            raise ValueError(f"motors must be one of {MOTOR_MODELS}, not {motors!r}")
        self.params = params
        self.motors = motors
        self.m = float(params.mass)
        self.g = float(params.gravity)
        self.kF = float(params.kF)
        self.kM = float(params.kM)
        self.km = float(params.km) if motors == FIRST_ORDER else 0.0
        self.L = float(params.arm_length)
        self.gamma = float(params.gamma)
        self.I = [[float(v) for v in row] for row in params.I]
        self.invI = [[float(v) for v in row] for row in params.invI]
        self.unmix = [[float(v) for v in row] for row in params.unmixer]
        self.f_min = float(params.rotor_thrust_min)
        self.f_max = float(params.rotor_thrust_max)
        self.w_min = float(params.rotor_speed_min)
        self.w_max = float(params.rotor_speed_max)
        self._rates = self._make_rates()

    # ----- commands to rotors ---------------------------------------------
    def rotor_command(self, F: float, M, k: int = 0) -> tuple:
        """Commanded rotor speeds (rpm) for total thrust F (N) and moment M (N m).

        Returns (speeds, n_saturated): the four speeds after each rotor's thrust
        is clamped to [minF/4, maxF/4], and how many rotors were clamped. k, the
        control tick, matters only to a disturbed plant (``reference.plant``).
        """
        u = (float(F), float(M[0]), float(M[1]), float(M[2]))
        # A finite but absurd command (say 1e308 N) would overflow in the mixing
        # sums and give inf - inf = NaN; scaling it down keeps its direction, and
        # so which rotors saturate high or low, while staying finite.
        big = max(abs(u[0]), abs(u[1]), abs(u[2]), abs(u[3]))
        if big > 1e100:
            u = tuple(v * (1e100 / big) for v in u)
        u0, u1, u2, u3 = u
        f_min, f_max, kF = self.f_min, self.f_max, self.kF
        (a0, a1, a2, a3), (b0, b1, b2, b3), (c0, c1, c2, c3), (d0, d1, d2, d3) = self.unmix
        # the four rows of the unmixing written out: the loop's own cost was half of this call's
        f1 = a0 * u0 + a1 * u1 + a2 * u2 + a3 * u3
        f2 = b0 * u0 + b1 * u1 + b2 * u2 + b3 * u3
        f3 = c0 * u0 + c1 * u1 + c2 * u2 + c3 * u3
        f4 = d0 * u0 + d1 * u1 + d2 * u2 + d3 * u3
        n_sat = 0
        if f1 < f_min or f1 > f_max:
            f1, n_sat = (f_min if f1 < f_min else f_max), n_sat + 1
        if f2 < f_min or f2 > f_max:
            f2, n_sat = (f_min if f2 < f_min else f_max), n_sat + 1
        if f3 < f_min or f3 > f_max:
            f3, n_sat = (f_min if f3 < f_min else f_max), n_sat + 1
        if f4 < f_min or f4 > f_max:
            f4, n_sat = (f_min if f4 < f_min else f_max), n_sat + 1
        return [math.sqrt(f1 / kF), math.sqrt(f2 / kF), math.sqrt(f3 / kF), math.sqrt(f4 / kF)], n_sat

    def speed_command(self, speeds, k: int = 0) -> tuple:
        """Commanded rotor speeds as a flightsim controller gives them (its cmd_motor_speeds).

        Returns (speeds, n_saturated): each speed clipped to [rotor_speed_min, rotor_speed_max],
        as the course's simulator clips them, and how many were clipped. k: as in rotor_command.
        """
        lo, hi = self.w_min, self.w_max
        out, n_sat = [], 0
        for w in speeds:
            w = float(w)
            if w < lo or w > hi:
                w, n_sat = (lo if w < lo else hi), n_sat + 1
            out.append(w)
        return out, n_sat

    def asked_wrench(self, speeds) -> tuple:
        """Thrust (N) and moment (N m) that commanded rotor speeds ask for before the upper clip:
        a negative speed asks for no thrust (the course's clip at 0), a speed past the top is
        taken as given, so the record shows what the controller wanted."""
        return self.wrench([max(0.0, float(w)) for w in speeds])

    def wrench(self, rotor_speeds) -> tuple:
        """Thrust (N) and moment (N m) that the rotors produce at these speeds (rpm)."""
        kF, L, gamma = self.kF, self.L, self.gamma
        w1, w2, w3, w4 = rotor_speeds
        f1, f2, f3, f4 = kF * w1 * w1, kF * w2 * w2, kF * w3 * w3, kF * w4 * w4
        return f1 + f2 + f3 + f4, (L * (f2 - f4), L * (f3 - f1), gamma * (f1 - f2 + f3 - f4))

    # ----- equations of motion ----------------------------------------------
    def _make_rates(self, yaw_moment=None):
        """The right-hand side without the position rows, as a closure over the constants.

        yaw_moment: None, where the yaw moment comes from the rotors (the physics), or a
        one-element list whose value (N m) is the yaw moment, as the course's rule has it
        (``CourseThrustLimits``).

        rates(quat 4, omega 3, rotor speeds 4, commanded speeds 4) -> the 14
        derivatives of vel, quat, omega and rotor speeds. Positions do not enter
        the forces, and their derivative is the velocity itself, so the RK4 step
        below needs no stage state for them. Constants live in the closure
        because local names are the cheapest lookups Python has.
        """
        kF, L, gamma, m, g, km = self.kF, self.L, self.gamma, self.m, self.g, self.km
        (i00, i01, i02), (i10, i11, i12), (i20, i21, i22) = self.I
        (j00, j01, j02), (j10, j11, j12), (j20, j21, j22) = self.invI

        def rates(qw, qx, qy, qz, p, q, r, w1, w2, w3, w4, d1, d2, d3, d4):
            f1, f2, f3, f4 = kF * w1 * w1, kF * w2 * w2, kF * w3 * w3, kF * w4 * w4
            u1 = f1 + f2 + f3 + f4
            mx = L * (f2 - f4)
            my = L * (f3 - f1)
            mz = gamma * (f1 - f2 + f3 - f4) if yaw_moment is None else yaw_moment[0]
            # Thrust along b3, the third column of R(q / |q|), in the world frame.
            n2 = qw * qw + qx * qx + qy * qy + qz * qz
            a = u1 / (m * n2)
            # I w, then the Euler equation's right-hand side M - w x (I w).
            hx = i00 * p + i01 * q + i02 * r
            hy = i10 * p + i11 * q + i12 * r
            hz = i20 * p + i21 * q + i22 * r
            tx = mx - (q * hz - r * hy)
            ty = my - (r * hx - p * hz)
            tz = mz - (p * hy - q * hx)
            return (a * 2.0 * (qx * qz + qw * qy),
                    a * 2.0 * (qy * qz - qw * qx),
                    a * (qw * qw - qx * qx - qy * qy + qz * qz) - g,
                    0.5 * (-qx * p - qy * q - qz * r),
                    0.5 * (qw * p + qy * r - qz * q),
                    0.5 * (qw * q + qz * p - qx * r),
                    0.5 * (qw * r + qx * q - qy * p),
                    j00 * tx + j01 * ty + j02 * tz,
                    j10 * tx + j11 * ty + j12 * tz,
                    j20 * tx + j21 * ty + j22 * tz,
                    km * (d1 - w1), km * (d2 - w2), km * (d3 - w3), km * (d4 - w4))

        return rates

    def derivative(self, s, w_des) -> list:
        """ds/dt at state s with commanded rotor speeds w_des (rpm), held constant."""
        return [s[3], s[4], s[5], *self._rates(*s[6:17], *w_des)]

    def rk4_step(self, s, w_des, h: float) -> list:
        """One classical Runge-Kutta step of length h (s); the quaternion is renormalised after it.

        Written out on plain floats (no stage lists): the same arithmetic as
        s + h/6 (k1 + 2 (k2 + k3) + k4), at about two thirds of the cost.
        """
        f = self._rates
        x, y, z, vx, vy, vz, qw, qx, qy, qz, p, q, r, w1, w2, w3, w4 = s
        d1, d2, d3, d4 = w_des
        hh = 0.5 * h
        a = f(qw, qx, qy, qz, p, q, r, w1, w2, w3, w4, d1, d2, d3, d4)
        bvx, bvy, bvz = vx + hh * a[0], vy + hh * a[1], vz + hh * a[2]
        b = f(qw + hh * a[3], qx + hh * a[4], qy + hh * a[5], qz + hh * a[6],
              p + hh * a[7], q + hh * a[8], r + hh * a[9],
              w1 + hh * a[10], w2 + hh * a[11], w3 + hh * a[12], w4 + hh * a[13], d1, d2, d3, d4)
        cvx, cvy, cvz = vx + hh * b[0], vy + hh * b[1], vz + hh * b[2]
        c = f(qw + hh * b[3], qx + hh * b[4], qy + hh * b[5], qz + hh * b[6],
              p + hh * b[7], q + hh * b[8], r + hh * b[9],
              w1 + hh * b[10], w2 + hh * b[11], w3 + hh * b[12], w4 + hh * b[13], d1, d2, d3, d4)
        dvx, dvy, dvz = vx + h * c[0], vy + h * c[1], vz + h * c[2]
        d = f(qw + h * c[3], qx + h * c[4], qy + h * c[5], qz + h * c[6],
              p + h * c[7], q + h * c[8], r + h * c[9],
              w1 + h * c[10], w2 + h * c[11], w3 + h * c[12], w4 + h * c[13], d1, d2, d3, d4)
        h6 = h / 6.0
        # The weighted sum written out per state (a zip over five tuples cost a fifth of the step);
        # position: its stage derivatives are the stage velocities.
        qw = qw + h6 * (a[3] + 2.0 * (b[3] + c[3]) + d[3])
        qx = qx + h6 * (a[4] + 2.0 * (b[4] + c[4]) + d[4])
        qy = qy + h6 * (a[5] + 2.0 * (b[5] + c[5]) + d[5])
        qz = qz + h6 * (a[6] + 2.0 * (b[6] + c[6]) + d[6])
        n = math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
        return [x + h6 * (vx + 2.0 * (bvx + cvx) + dvx),
                y + h6 * (vy + 2.0 * (bvy + cvy) + dvy),
                z + h6 * (vz + 2.0 * (bvz + cvz) + dvz),
                vx + h6 * (a[0] + 2.0 * (b[0] + c[0]) + d[0]),
                vy + h6 * (a[1] + 2.0 * (b[1] + c[1]) + d[1]),
                vz + h6 * (a[2] + 2.0 * (b[2] + c[2]) + d[2]),
                qw / n, qx / n, qy / n, qz / n,
                p + h6 * (a[7] + 2.0 * (b[7] + c[7]) + d[7]),
                q + h6 * (a[8] + 2.0 * (b[8] + c[8]) + d[8]),
                r + h6 * (a[9] + 2.0 * (b[9] + c[9]) + d[9]),
                w1 + h6 * (a[10] + 2.0 * (b[10] + c[10]) + d[10]),
                w2 + h6 * (a[11] + 2.0 * (b[11] + c[11]) + d[11]),
                w3 + h6 * (a[12] + 2.0 * (b[12] + c[12]) + d[12]),
                w4 + h6 * (a[13] + 2.0 * (b[13] + c[13]) + d[13])]

    def advance(self, s, w_des, dt: float, substeps: int, k: int = 0) -> list:
        """Hold w_des (zero-order hold) and integrate over dt in equal substeps (k: as in rotor_command)."""
        if self.motors == IDEAL:
            s = s[:13] + list(w_des)
        h = dt / substeps
        for _ in range(substeps):
            s = self.rk4_step(s, w_des, h)
        return s


class CourseThrustLimits(NanoplusDynamics):
    """The course simulator's thrust rule, for a scenario's ``thrust_limits: course``.

    The course's quadEOM limits the thrust and the roll and pitch moments through the
    rotors, but passes the yaw moment through unlimited:

        thrusts  = A [F, M1, M2], A the pseudo-inverse of equation (7)'s first three rows
                   (each rotor 0.25 F, plus or minus 0.5 M1 / L or 0.5 M2 / L)
        clamped  = each within [minF/4, maxF/4]
        F, M1, M2 = equation (7)'s first three rows times clamped;  M3 as commanded

    so a huge yaw demand takes no thrust away from holding the vehicle up, as it does on
    the real vehicle (``NanoplusDynamics``, the default). Ideal motors only: the course has
    no motor model. The rotor speeds recorded are those of the clamped thrusts; the yaw
    moment applied is the commanded one.
    """

    def __init__(self, params: VehicleParams):
        super().__init__(params, IDEAL)
        self._yaw = [0.0]
        self._rates = self._make_rates(self._yaw)
        half = 0.5 / self.L
        # [F, M1, M2] -> rotor thrusts: rotors 1 and 3 on b1 carry pitch, 2 and 4 on b2 carry roll
        self.allocate = ((0.25, 0.0, -half), (0.25, half, 0.0), (0.25, 0.0, half), (0.25, -half, 0.0))

    def rotor_command(self, F: float, M, k: int = 0) -> tuple:
        u = (float(F), float(M[0]), float(M[1]))
        yaw = float(M[2])
        big = max(abs(u[0]), abs(u[1]), abs(u[2]), abs(yaw))
        if big > 1e100:  # as NanoplusDynamics.rotor_command: finite sums, the same direction
            u, yaw = tuple(v * (1e100 / big) for v in u), yaw * (1e100 / big)
        speeds, n_sat = [], 0
        f_min, f_max, kF = self.f_min, self.f_max, self.kF
        for row in self.allocate:
            f = row[0] * u[0] + row[1] * u[1] + row[2] * u[2]
            if f < f_min:
                f, n_sat = f_min, n_sat + 1
            elif f > f_max:
                f, n_sat = f_max, n_sat + 1
            speeds.append(math.sqrt(f / kF))
        self._yaw[0] = yaw  # held, like the rotor speeds, until the next command
        return speeds, n_sat

    def speed_command(self, speeds, k: int = 0) -> tuple:
        clipped, n_sat = super().speed_command(speeds, k)
        self._yaw[0] = super().wrench(clipped)[1][2]  # rotor speeds carry their own yaw moment
        return clipped, n_sat

    def wrench(self, rotor_speeds) -> tuple:
        F, (mx, my, _) = super().wrench(rotor_speeds)
        return F, (mx, my, self._yaw[0])


def make_dynamics(params: VehicleParams, motors: str = FIRST_ORDER, thrust_limits: str = PER_ROTOR):
    """The plant for a motor model and a thrust rule (``THRUST_LIMITS``)."""
    if thrust_limits not in THRUST_LIMITS:
        raise ValueError(f"thrust_limits must be one of {THRUST_LIMITS}, not {thrust_limits!r}")
    if thrust_limits == PER_ROTOR:
        return NanoplusDynamics(params, motors)
    if motors != IDEAL:
        raise ValueError("the course's thrust rule goes with ideal motors: the course's simulator has no "
                         "motor model")
    return CourseThrustLimits(params)
