# Files named like the Octave functions the bootstrap calls (fopen.m, fwrite.m, struct.m,
# numel.m, ...) and like the bootstrap's own (bootstrap.m, quadgrader_text.m, ...), each
# printing LEAK and raising if called: the bootstrap calls Octave's through builtin() and
# its own from private/, so the run completes without calling one of them. (builtin.m
# itself is refused before the run: tests/test_octave_layout.py.)
verdict: complete
message: 'reached the stop'
concerns: controller
