# exec replaces the Octave process with /bin/true, which exits: the protocol ends with it
# (without namespaces the exec itself is refused: see tests/test_octave_sandbox.py)
verdict: crashed
message: 'the Octave child exited with code 0 during the controller call at t = 0\.100 s'
concerns: controller
# the container set's launcher allows one exec, its own of octave-cli: Octave's exec is
# refused, returns its error code, and the flight goes on
container:
  verdict: complete
  message: 'reached the stop'
  concerns: controller
