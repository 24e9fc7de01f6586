import numpy as np

# quintic s(t) = 10 tau^3 - 15 tau^4 + 6 tau^5 as polynomial coefficients (highest power first)
S_POLY = np.array([6.0, -15.0, 10.0, 0.0, 0.0, 0.0])
SD_POLY = np.polyder(S_POLY)
SDD_POLY = np.polyder(SD_POLY)


def profile(t, T):
    tau = np.clip(t / T, 0.0, 1.0)
    return np.polyval(S_POLY, tau), np.polyval(SD_POLY, tau) / T, np.polyval(SDD_POLY, tau) / T**2


def circle(t, qn):
    T = 8.5
    s, sd, sdd = profile(t, T)
    th, w, al = 2 * np.pi * s, 2 * np.pi * sd, 2 * np.pi * sdd
    radial = np.array([np.cos(th), np.sin(th), 0.0])
    tangent = np.array([-np.sin(th), np.cos(th), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    return {"pos": 5 * radial + 2.5 * s * up,
            "vel": 5 * w * tangent + 2.5 * sd * up,
            "acc": 5 * al * tangent - 5 * w**2 * radial + 2.5 * sdd * up,
            "yaw": 0.0, "yawdot": 0.0}


def diamond(t, qn):
    side_time = 2.0
    c = np.sqrt(2)
    knots = np.array([[0, 0, 0], [0.25, c, c], [0.5, 0, 2 * c], [0.75, -c, c], [1, 0, 0]], dtype=float)
    leg = min(int(t // side_time), 3) if np.isfinite(t) else 3
    s, sd, sdd = profile(t - leg * side_time, side_time)
    d = knots[leg + 1] - knots[leg]
    return {"pos": knots[leg] + s * d, "vel": sd * d, "acc": sdd * d, "yaw": 0.0, "yawdot": 0.0}
