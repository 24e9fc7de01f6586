function code = error_code(err, usual)
% ERROR_CODE  ERR_MEMORY for Octave's out-of-memory error (the address-space limit), else usual.
% Private to the bootstrap's directory: no file of a submission can stand in for it, and
% every Octave function it calls goes through builtin().
P = quadgrader_protocol();
code = usual;
if builtin('strcmp', err.identifier, 'Octave:bad-alloc') || ~builtin('isempty', builtin('strfind', err.message, 'out of memory'))
  code = P.ERR_MEMORY;
end
end
