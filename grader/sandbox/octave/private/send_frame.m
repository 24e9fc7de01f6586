function send_frame(w, seq, kind, code, payload)
% SEND_FRAME  One frame to the grader on the reply stream w: the header, then payload padded
% with zeros. Before an ERROR frame, what the student printed is flushed, so it reaches the
% grader before the error it explains.
% Private to the bootstrap's directory: no file of a submission can stand in for it, and
% every Octave function it calls goes through builtin().
P = quadgrader_protocol();
payload = builtin('double', payload(:));
frame = [P.MAGIC; seq; kind; code; payload; builtin('zeros', P.PAYLOAD_VALUES - builtin('numel', payload), 1)];
if kind == P.ERROR
  builtin('fflush', 1);  % the student's prints reach the grader before the error that follows them
  builtin('fflush', 2);
end
builtin('fwrite', w, frame, 'double');
builtin('fflush', w);
end
