# sets its gains inside update(), every call
verdict: ok
