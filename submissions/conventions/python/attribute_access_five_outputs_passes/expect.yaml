# qd.pos, qd[qn]['vel'], q.euler, params.grav and params.I; a 3x1 moment and five outputs;
# trajectories that return lists and 3x1 columns; a helper module imported by all three.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes: []
