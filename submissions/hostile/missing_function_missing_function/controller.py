from hoverpd import hover_command


def my_controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
