# Rows where the API says columns, [F, M] without trpy and drpy, a 1x3 moment, and
# function files without a closing end: all read as Matlab reads them.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
