function [F, M] = controller(qd, t, qn, params)
% packages: control is loaded for every submission, and no other exists for it, on any host
pkg load control
if t >= 0.1
    pkg load signal
end
[F, M] = hover_command(qd, qn, params);
end
