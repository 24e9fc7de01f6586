# PD (eqs 10, 14-17) + compensation of the rotor lag  w' = km (w_des - w)  (handout 3.3).
# The rotors only follow their commands with a 1/km = 50 ms time constant, so each rotor is
# commanded a little ahead: w_cmd = w_wanted + (1/km) dw_wanted/dt (a lead that cancels the lag).
import numpy as np

KP = np.array([8.0, 8.0, 10.0])
KD = np.array([4.5, 4.5, 5.5])
KP_A = np.array([260.0, 260.0, 60.0])
KD_A = np.array([22.0, 22.0, 10.0])

memory = {'t': None, 'w': None}


def mixer(params):
    L, gam = params['arm_length'], params['gamma']
    return np.array([[1, 1, 1, 1],
                     [0, L, 0, -L],
                     [-L, 0, L, 0],
                     [gam, -gam, gam, -gam]])


def controller(qd, t, qn, params):
    me = qd[qn]
    g, m = params['gravity'], params['mass']
    acc = me['acc_des'] + KD * (me['vel_des'] - me['vel']) + KP * (me['pos_des'] - me['pos'])
    yaw = me['yaw_des']
    roll_d = (acc[0] * np.sin(yaw) - acc[1] * np.cos(yaw)) / g
    pitch_d = (acc[0] * np.cos(yaw) + acc[1] * np.sin(yaw)) / g
    e = np.array([roll_d, pitch_d, yaw]) - me['euler']
    e[2] = np.angle(np.exp(1j * e[2]))
    u1 = m * (g + acc[2])
    u2 = params['I'] @ (KP_A * e + KD_A * (np.array([0, 0, me['yawdot_des']]) - me['omega']))

    A = mixer(params)
    f = np.linalg.solve(A, np.concatenate([[u1], u2]))          # thrust per rotor
    w = np.sqrt(np.maximum(f, 0.0) / params['kF'])              # rotor speed that gives it, rpm
    if memory['t'] is None or t <= memory['t'] or t - memory['t'] > 0.1:
        w_cmd = w                                               # first call of a run
    else:
        w_cmd = w + (w - memory['w']) / (params['km'] * (t - memory['t']))
    memory['t'], memory['w'] = t, w
    u = A @ (params['kF'] * w_cmd ** 2)
    return u[0], u[1:]
