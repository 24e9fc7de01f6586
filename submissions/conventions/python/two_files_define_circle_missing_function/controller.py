import numpy as np

GAINS = dict(kx=6.5, dx=4.5, kz=9.0, dz=5.5, kr=140.0, dr=13.0, ky=30.0, dy=7.0)


def controller(qd, t, qn, params):
    d = qd[qn]
    g, m = params['gravity'], params['mass']
    k = GAINS
    e, ed = d['pos_des'] - d['pos'], d['vel_des'] - d['vel']
    a = d['acc_des'] + np.array([k['dx'], k['dx'], k['dz']]) * ed + np.array([k['kx'], k['kx'], k['kz']]) * e
    R_yaw = np.array([[np.sin(d['yaw_des']), -np.cos(d['yaw_des'])],
                      [np.cos(d['yaw_des']), np.sin(d['yaw_des'])]])
    roll_d, pitch_d = R_yaw @ a[:2] / g
    ang = np.array([roll_d, pitch_d, d['yaw_des']]) - d['euler']
    ang[2] = np.angle(np.exp(1j * ang[2]))
    rates = np.array([0.0, 0.0, d['yawdot_des']]) - d['omega']
    u2 = np.array([k['kr'], k['kr'], k['ky']]) * ang + np.array([k['dr'], k['dr'], k['dy']]) * rates
    return m * (g + a[2]), np.dot(params['I'], u2)
