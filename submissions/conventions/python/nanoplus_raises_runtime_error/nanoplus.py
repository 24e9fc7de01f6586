def nanoplus():
    params = {'mass': 0.176}
    params['Kp'] = params['kp_typo'] * 2
    return params
