# A Python port of the course's Matlab as students write it: qd['pos'] for the one
# quadrotor, params['grav'], and circle and diamond together in trajectories.py.
verdicts: {hover: ok, helix: ok, diamond: ok}
notes:
  - 'circle\(\) was taken from trajectories\.py, the only file that defines it \(there is no circle\.py\)'
  - 'diamond\(\) was taken from trajectories\.py'
