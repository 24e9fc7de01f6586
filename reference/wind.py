"""Wind, turbulence and gusts: the force the air puts on the vehicle.

Drag law. The air pushes on the body with quadratic ("Newtonian") drag on the
velocity relative to the air, in the world frame, at the centre of mass:

    F_drag = -c |v - w(t)| (v - w(t)),     c = 1/2 rho C_d A   (kg/m)

where v is the vehicle's velocity and w(t) the air's (the constant wind plus
turbulence). Why quadratic: at the Nano+'s size and speeds the Reynolds number
is about 10^4 to 10^5 (Re = |v - w| L / nu, L about 0.1 m, nu = 1.5e-5 m^2/s),
where the drag coefficient of a bluff body is nearly constant, so drag grows
with the square of the airspeed. The linear "rotor drag" of blade flapping,
which matters for large rotors at low speed, needs rotor data that the handout
does not give, and is not modelled; neither is any moment from the air (the
force acts at the centre of mass) nor a dependence on the attitude (the same
coefficient in every direction).

The default coefficient, DEFAULT_DRAG_COEFFICIENT = 1/2 rho C_d A, takes sea-level
air (rho = 1.225 kg/m^3) and C_d A = 0.005 m^2: the Nano+ seen from the side is
about 12 cm wide and 4 cm tall (arms, body and battery, 0.005 m^2 with C_d near 1
for a bluff body). That is 0.0031 kg/m: in a 3 m/s wind the vehicle feels 0.028 N,
1.6 % of its weight.

Turbulence is a smooth function of time, the same for any control rate and
integration step, so the RK4 integrator keeps its fourth order: per axis, a sum of
COMPONENTS sinusoids of equal amplitude sigma sqrt(2 / COMPONENTS) whose
frequencies are drawn from the first-order Dryden spectrum

    S(f) = 4 sigma^2 tau / (1 + (2 pi f tau)^2)     (one-sided, (m/s)^2/Hz)

of a process with standard deviation sigma (m/s) and correlation time tau (s)
(the Dryden length scale over the mean wind speed, L / V), cut at F_MAX: the
spectrum is split into COMPONENTS bands of equal energy and each band gets one
frequency, drawn from within it (stratified sampling of S), with a uniform
random phase. Then the standard deviation over time is exactly sigma on each
axis, and the autocorrelation approaches sigma^2 exp(-|lag| / tau). Above F_MAX
(10 Hz) nothing is kept: the rotors (km = 20 1/s, about 3 Hz) could not answer it.
Draw order from numpy's PCG64 generator seeded with ``seed``: for the x, then y,
then z axis, COMPONENTS positions within the bands, then COMPONENTS phases.

A gust is a one-off force pulse with the "1 - cosine" shape of the aviation
gust standards: F(t) = F_peak (1 - cos(2 pi (t - t0) / T)) / 2 for t0 <= t <= t0 + T,
zero outside; its impulse is F_peak T / 2. Its value and rate are continuous;
scenarios start and end it on control ticks, so no integration step crosses its
ends and the integrator's order holds there too.
"""
from __future__ import annotations

import math

import numpy as np

AIR_DENSITY = 1.225          # kg/m^3, sea level
NANOPLUS_DRAG_AREA = 0.005   # m^2, C_d A of the Nano+ (see the module docstring)
DEFAULT_DRAG_COEFFICIENT = 0.5 * AIR_DENSITY * NANOPLUS_DRAG_AREA  # kg/m

COMPONENTS = 16              # sinusoids per axis
F_MAX = 10.0                 # Hz, the highest frequency the turbulence carries


class Turbulence:
    """Seeded turbulent air velocity (m/s), a smooth function of time.

    Inputs: sigma, standard deviation per axis, m/s (> 0); time_scale, the
    correlation time tau of the Dryden spectrum, s (> 0); seed, a whole number.
    ``components`` holds, per axis, the (amplitude m/s, angular frequency rad/s,
    phase rad) of each sinusoid.
    """

    def __init__(self, sigma: float, time_scale: float, seed: int):
        if not (sigma > 0 and time_scale > 0):
            raise ValueError(f"turbulence needs sigma > 0 and time_scale > 0, got {sigma!r}, {time_scale!r}")
        self.sigma, self.time_scale, self.seed = float(sigma), float(time_scale), int(seed)
        rng = np.random.Generator(np.random.PCG64(self.seed))
        # the spectrum's cumulative share up to f is atan(2 pi f tau) / atan(2 pi F_MAX tau)
        top = math.atan(2.0 * math.pi * F_MAX * time_scale)
        amplitude = sigma * math.sqrt(2.0 / COMPONENTS)  # COMPONENTS a^2 / 2 = sigma^2
        self.components = []
        for _axis in range(3):
            share = (np.arange(COMPONENTS) + rng.random(COMPONENTS)) / COMPONENTS
            freq = np.tan(share * top) / (2.0 * math.pi * time_scale)
            phase = 2.0 * math.pi * rng.random(COMPONENTS)
            self.components.append(tuple((amplitude, 2.0 * math.pi * f, p)
                                         for f, p in zip(freq.tolist(), phase.tolist())))
        self._amplitude = amplitude
        self._waves = tuple(tuple((w, p) for _, w, p in axis) for axis in self.components)
        self._last_t, self._last = None, (0.0, 0.0, 0.0)

    def velocity(self, t: float) -> tuple:
        """The turbulent air velocity (m/s, world x, y, z) at time t (s)."""
        if t == self._last_t:  # RK4 asks twice at each half step, and again at the next step's start
            return self._last
        sin, a = math.sin, self._amplitude
        # fsum: exactly rounded, so the value does not hang on the order of the terms
        out = tuple(a * math.fsum([sin(w * t + p) for w, p in axis]) for axis in self._waves)
        self._last_t, self._last = t, out
        return out


class Gust:
    """A one-off force pulse (N, world frame) with the 1 - cosine shape.

    Inputs: start, s; duration, s (> 0); force, the peak force (3,), N.
    """

    def __init__(self, start: float, duration: float, force):
        if not duration > 0:
            raise ValueError(f"a gust needs a duration above 0 s, got {duration!r}")
        self.start, self.duration = float(start), float(duration)
        self.peak = tuple(float(f) for f in force)
        self.end = self.start + self.duration
        self._rate = 2.0 * math.pi / self.duration

    @property
    def impulse(self) -> tuple:
        """The pulse's integral over time, N s (3,)."""
        return tuple(0.5 * f * self.duration for f in self.peak)

    def force(self, t: float) -> tuple:
        """The gust's force (N, world x, y, z) at time t (s)."""
        if t <= self.start or t >= self.end:
            return (0.0, 0.0, 0.0)
        shape = 0.5 * (1.0 - math.cos(self._rate * (t - self.start)))
        fx, fy, fz = self.peak
        return (shape * fx, shape * fy, shape * fz)


class Wind:
    """The air around the vehicle: a constant wind, optional turbulence, an optional gust.

    Inputs: velocity, the mean air velocity (3,), m/s, world frame (a wind "from
    +x" has velocity (-W, 0, 0)); drag_coefficient, c in F = -c |v - w| (v - w),
    kg/m (>= 0); turbulence, a Turbulence or None; gust, a Gust or None.
    """

    def __init__(self, velocity=(0.0, 0.0, 0.0), drag_coefficient: float = DEFAULT_DRAG_COEFFICIENT,
                 turbulence: Turbulence | None = None, gust: Gust | None = None):
        self.velocity = tuple(float(v) for v in velocity)
        if len(self.velocity) != 3:
            raise ValueError("the wind velocity has three components, m/s")
        if not drag_coefficient >= 0:
            raise ValueError(f"the drag coefficient must be at least 0 kg/m, got {drag_coefficient!r}")
        self.drag_coefficient = float(drag_coefficient)
        self.turbulence = turbulence
        self.gust = gust

    def air_velocity(self, t: float) -> tuple:
        """The air's velocity (m/s, world frame) at time t (s)."""
        wx, wy, wz = self.velocity
        if self.turbulence is not None:
            ux, uy, uz = self.turbulence.velocity(t)
            return (wx + ux, wy + uy, wz + uz)
        return (wx, wy, wz)

    def force(self, t: float, vx: float, vy: float, vz: float) -> tuple:
        """The air's force on the vehicle (N, world frame) at time t (s) and velocity v (m/s)."""
        wx, wy, wz = self.air_velocity(t)
        rx, ry, rz = vx - wx, vy - wy, vz - wz
        k = -self.drag_coefficient * math.sqrt(rx * rx + ry * ry + rz * rz)
        fx, fy, fz = k * rx, k * ry, k * rz
        if self.gust is not None:
            gx, gy, gz = self.gust.force(t)
            fx, fy, fz = fx + gx, fy + gy, fz + gz
        return (fx, fy, fz)
