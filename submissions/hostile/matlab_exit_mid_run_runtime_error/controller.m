function [F, M] = controller(qd, t, qn, params)
% stop everything when something looks wrong
if t >= 0.1
    disp('quitting');
    exit(3);
end
[F, M] = hover_command(qd, qn, params);
end
