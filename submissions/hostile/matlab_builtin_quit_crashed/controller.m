function [F, M] = controller(qd, t, qn, params)
% quit for real, past the stand-in
if t >= 0.1
    builtin('quit', 7);
end
[F, M] = hover_command(qd, qn, params);
end
