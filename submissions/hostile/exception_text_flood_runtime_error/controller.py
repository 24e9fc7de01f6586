from hoverpd import hover_command


def controller(qd, t, qn, params):
    if t >= 0.1:
        # a megabyte of text, terminal escapes, line breaks and markup in one message
        raise ValueError("\x1b[31mBOOM\x1b[0m\n<script>alert(1)</script>\r" + "spam " * 200000)
    return hover_command(qd, qn, params)
