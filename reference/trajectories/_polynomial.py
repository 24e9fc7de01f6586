"""Piecewise polynomials through waypoints that minimise snap (or jerk).

The path that minimises the integral of the squared r-th derivative through
fixed waypoints is, on each segment, a polynomial of degree 2r - 1 whose first
2r - 2 derivatives are continuous at the interior waypoints (the Euler-Lagrange
conditions; r = 2 gives the cubic spline). With the vehicle at rest at both
ends (derivatives 1 .. r-1 zero there) these conditions are exactly as many
linear equations as coefficients, so one square solve gives the optimum:
    r per end point, and 2 (position on each side) + 2r - 2 (continuity) per
    interior waypoint: 2r + 2r (n - 1) = 2r n equations for n segments.
Each segment is written in its own normalised time tau = (t - t_i) / T_i in
[0, 1], and each continuity row is scaled by the segments' mean duration, to
keep the matrix well conditioned.
"""
from __future__ import annotations

import bisect
import math

import numpy as np


def _derivative_row(degree: int, j: int, tau: float) -> np.ndarray:
    """d^j/dtau^j of [1, tau, ..., tau^degree] at tau."""
    row = np.zeros(degree + 1)
    for k in range(j, degree + 1):
        row[k] = math.factorial(k) / math.factorial(k - j) * tau ** (k - j)
    return row


def solve_coefficients(values: np.ndarray, durations: np.ndarray, r: int) -> np.ndarray:
    """Coefficients (n, 2r, dims) in normalised time for values (n+1, dims) at the waypoints.

    Inputs: values, waypoint values (any units) per dimension; durations, (n,) s;
    r, the derivative minimised (3 jerk, 4 snap).
    """
    n = len(durations)
    nc = 2 * r
    deg = nc - 1
    A = np.zeros((nc * n, nc * n))
    b = np.zeros((nc * n, values.shape[1]))
    row = 0

    def put(seg, coeffs, rhs=None, scale=1.0):
        nonlocal row
        A[row, seg * nc:(seg + 1) * nc] += scale * coeffs
        if rhs is not None:
            b[row] = rhs
    # rest at the start and at the end
    for j in range(r):
        put(0, _derivative_row(deg, j, 0.0), values[0] if j == 0 else 0.0)
        row += 1
        put(n - 1, _derivative_row(deg, j, 1.0), values[n] if j == 0 else 0.0)
        row += 1
    for i in range(1, n):
        put(i - 1, _derivative_row(deg, 0, 1.0), values[i])
        row += 1
        put(i, _derivative_row(deg, 0, 0.0), values[i])
        row += 1
        Tm = 0.5 * (durations[i - 1] + durations[i])
        for j in range(1, 2 * r - 1):
            # p_{i-1}^(j)(t_i) - p_i^(j)(t_i) = 0, in time units scaled by Tm^j
            put(i - 1, _derivative_row(deg, j, 1.0), scale=(Tm / durations[i - 1]) ** j)
            put(i, _derivative_row(deg, j, 0.0), scale=-(Tm / durations[i]) ** j)
            row += 1
    coeffs = np.linalg.solve(A, b)
    return coeffs.reshape(n, nc, values.shape[1])


class PiecewisePolynomial:
    """Evaluates the solved segments: value, first and second time derivative.

    Inputs: values (n+1, dims) at the waypoints; durations (n,) s; r (3 or 4).
    """

    def __init__(self, values, durations, r: int):
        self.durations = np.asarray(durations, dtype=float)
        self.starts = np.concatenate([[0.0], np.cumsum(self.durations)])
        self.coeffs = solve_coefficients(np.asarray(values, dtype=float), self.durations, r)
        deg = 2 * r - 1
        k = np.arange(deg + 1, dtype=float)
        self._d1 = k[1:]                    # coefficients of d/dtau
        self._d2 = (k * (k - 1.0))[2:]      # and of d2/dtau2

    @property
    def total(self) -> float:
        return float(self.starts[-1])

    def __call__(self, t: float):
        """(value, d/dt, d2/dt2) at t in [0, total] s, each (dims,)."""
        i = min(len(self.durations) - 1, max(0, bisect.bisect_right(self.starts, t) - 1))
        T = self.durations[i]
        tau = (t - self.starts[i]) / T
        c = self.coeffs[i]
        powers = tau ** np.arange(c.shape[0], dtype=float)
        value = powers @ c
        first = (self._d1 * powers[:-1]) @ c[1:] / T
        second = (self._d2 * powers[:-2]) @ c[2:] / (T * T)
        return value, first, second
