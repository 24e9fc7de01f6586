"""Pieces of the small programs the sandbox tests run as confined children."""

# attempt(name, fn): out[name] becomes "allowed", or the class of the OSError that refused it
ATTEMPT = r"""
out = {}
def attempt(name, fn):
    try:
        fn()
        out[name] = "allowed"
    except OSError as exc:
        out[name] = type(exc).__name__
"""
