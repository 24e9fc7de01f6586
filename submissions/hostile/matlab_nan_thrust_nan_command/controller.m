function [F, M] = controller(qd, t, qn, params)
% 0/0 in the thrust after a while
[F, M] = hover_command(qd, qn, params);
if t >= 0.1
    F = F * 0 / 0;
end
end
