import quadrotor_helpers_that_do_not_exist
from hoverpd import hover_command


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
