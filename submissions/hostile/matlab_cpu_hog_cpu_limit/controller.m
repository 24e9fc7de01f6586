function [F, M] = controller(qd, t, qn, params)
% 0.2 s of CPU per call, within the (raised) per-call deadline of this case
start = cputime;
while cputime - start < 0.2
end
[F, M] = hover_command(qd, qn, params);
end
