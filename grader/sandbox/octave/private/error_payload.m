function payload = error_payload(module, varargin)
% ERROR_PAYLOAD  The ERROR payload: field, problem, value (each 0 unless given, in that order),
% exception class (-1: Octave's, not one of Python's), line (-1), module.
% Private to the bootstrap's directory: no file of a submission can stand in for it, and
% every Octave function it calls goes through builtin().
given = [varargin{:}, 0, 0, 0];
payload = [given(1:3), -1, -1, module];
end
