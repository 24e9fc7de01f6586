# Helper files beside the API files (saturate.m, angle_wrap.m), local functions after the
# main one, nested functions that share the main function's variables, structs built
# with struct(...): all on the path and in scope as in Matlab.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
