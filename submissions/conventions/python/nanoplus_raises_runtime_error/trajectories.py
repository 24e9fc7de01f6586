def circle(t, qn):
    return {'pos': [5, 0, 0], 'vel': [0, 0, 0], 'acc': [0, 0, 0]}


def diamond(t, qn):
    return {'pos': [0, 0, 0], 'vel': [0, 0, 0], 'acc': [0, 0, 0]}
