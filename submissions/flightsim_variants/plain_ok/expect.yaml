# a hurried but sound solution: constant 1 m/s legs, clipped SE3
verdict: ok
