import numpy as np


def nanoplus():
    # copied from nanoplus.m, plus my gains
    m = 0.176
    g = 9.81
    I = np.array([[2.5e-4, 0, 2.55e-6],
                  [0, 2.32e-4, 0],
                  [2.55e-6, 0, 3.738e-4]])
    params = {}
    params['mass'] = m
    params['I'] = I
    params['invI'] = np.linalg.inv(I)
    params['grav'] = g
    params['arm_length'] = 0.086
    params['maxangle'] = 85 * np.pi / 180
    params['maxF'] = 2.5 * m * g
    params['minF'] = 0.05 * m * g
    # gains
    params['Kp'] = np.array([7.0, 7.0, 10.0])
    params['Kd'] = np.array([4.5, 4.5, 6.0])
    params['Kp_att'] = np.array([150.0, 150.0, 40.0])
    params['Kd_att'] = np.array([14.0, 14.0, 8.0])
    return params
