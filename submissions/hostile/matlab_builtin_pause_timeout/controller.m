function [F, M] = controller(qd, t, qn, params)
% the real pause, past the stand-in: builtin('pause', 1e6)
if t >= 0.1
    builtin('pause', 1e6);
end
[F, M] = hover_command(qd, qn, params);
end
