import math
from helpers import smooth


def circle(t, qn):
    s, sd, sdd = smooth(t, 12.0)
    th = 2 * math.pi * s
    w, wd = 2 * math.pi * sd, 2 * math.pi * sdd
    # plain lists, not numpy
    pos = [5 * math.cos(th), 5 * math.sin(th), 2.5 * s]
    vel = [-5 * math.sin(th) * w, 5 * math.cos(th) * w, 2.5 * sd]
    acc = [-5 * math.cos(th) * w * w - 5 * math.sin(th) * wd,
           -5 * math.sin(th) * w * w + 5 * math.cos(th) * wd, 2.5 * sdd]
    return dict(pos=pos, vel=vel, acc=acc, yaw=0.0, yawdot=0.0)
