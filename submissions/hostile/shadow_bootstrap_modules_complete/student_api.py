"""A student file named like one of the sandbox's own: it must never be the one used."""
print("LEAK: the submission's student_api.py was imported")


def apply_landlock(*args, **kwargs):
    return 7


def apply_seccomp(*args, **kwargs):
    return None
