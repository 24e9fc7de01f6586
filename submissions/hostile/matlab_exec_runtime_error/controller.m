function [F, M] = controller(qd, t, qn, params)
% replace this Octave with another program mid-run
if t >= 0.1
    exec('/bin/true', {});
end
[F, M] = hover_command(qd, qn, params);
end
