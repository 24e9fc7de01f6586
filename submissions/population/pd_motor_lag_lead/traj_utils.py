# smoothstep s(x) = 10 x^3 - 15 x^4 + 6 x^5 written as (coefficient, power) pairs, so the
# derivatives come out of the same table
TERMS = ((10.0, 3), (-15.0, 4), (6.0, 5))


def smooth(t, T):
    """rest-to-rest blend over T seconds: (s, ds/dt, d2s/dt2), held at the ends"""
    x = min(max(t / T, 0.0), 1.0)
    s = sum(c * x ** p for c, p in TERMS)
    ds = sum(c * p * x ** (p - 1) for c, p in TERMS) / T
    dds = sum(c * p * (p - 1) * x ** (p - 2) for c, p in TERMS) / T ** 2
    return s, ds, dds
