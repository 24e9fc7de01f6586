import numpy as np

T = 9.0


def quintic_coeffs(T, p0, v0, a0, p1, v1, a1):
    # solve for c in p(t) = c0 + c1 t + ... + c5 t^5 from the six boundary conditions
    A = np.array([[1, 0, 0, 0, 0, 0],
                  [0, 1, 0, 0, 0, 0],
                  [0, 0, 2, 0, 0, 0],
                  [1, T, T**2, T**3, T**4, T**5],
                  [0, 1, 2 * T, 3 * T**2, 4 * T**3, 5 * T**4],
                  [0, 0, 2, 6 * T, 12 * T**2, 20 * T**3]], dtype=float)
    return np.linalg.solve(A, np.array([p0, v0, a0, p1, v1, a1], dtype=float))


def poly_eval(c, t):
    p = sum(c[i] * t**i for i in range(6))
    v = sum(i * c[i] * t**(i - 1) for i in range(1, 6))
    a = sum(i * (i - 1) * c[i] * t**(i - 2) for i in range(2, 6))
    return p, v, a


# angle goes 0 -> 2 pi, height 0 -> 2.5
C_ANG = quintic_coeffs(T, 0, 0, 0, 2 * np.pi, 0, 0)
C_Z = quintic_coeffs(T, 0, 0, 0, 2.5, 0, 0)


def circle(t, qn):
    t = min(max(t, 0.0), T)
    th, w, al = poly_eval(C_ANG, t)
    z, zd, zdd = poly_eval(C_Z, t)
    pos = np.array([5 * np.cos(th), 5 * np.sin(th), z])
    vel = np.array([-5 * np.sin(th) * w, 5 * np.cos(th) * w, zd])
    acc = np.array([-5 * np.cos(th) * w * w - 5 * np.sin(th) * al,
                    -5 * np.sin(th) * w * w + 5 * np.cos(th) * al, zdd])
    return {"pos": pos, "vel": vel, "acc": acc, "yaw": 0.0, "yawdot": 0.0}
