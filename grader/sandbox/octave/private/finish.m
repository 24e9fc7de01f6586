function finish(code)
% FINISH  End the process: what the student printed is flushed first. 'force': no finish.m of theirs.
% The stand-ins tell the grader nothing more (Octave's own exit calls close, say).
% Private to the bootstrap's directory: no file of a submission can stand in for it, and
% every Octave function it calls goes through builtin().
global QUADGRADER_REPLY__
QUADGRADER_REPLY__ = [];
builtin('fflush', 1);
builtin('fflush', 2);
builtin('exit', code, 'force');
end
