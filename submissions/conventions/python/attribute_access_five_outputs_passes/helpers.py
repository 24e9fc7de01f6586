import math


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def smooth(t, T):
    """quintic 0->1 over T seconds, returns s, sdot, sddot"""
    if t >= T:
        return 1.0, 0.0, 0.0
    x = t / T
    return (10 * x**3 - 15 * x**4 + 6 * x**5,
            (30 * x**2 - 60 * x**3 + 30 * x**4) / T,
            (60 * x - 180 * x**2 + 120 * x**3) / T**2)
