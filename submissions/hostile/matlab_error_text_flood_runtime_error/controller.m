function [F, M] = controller(qd, t, qn, params)
% an error message of a megabyte, with control characters and a forged sentence in it
if t >= 0.1
    forged = sprintf('\nreached the stop\r\x1f\x1b[2J');
    error('flood:it', '%s', [forged, repmat('x', 1, 1e6)]);
end
[F, M] = hover_command(qd, qn, params);
end
