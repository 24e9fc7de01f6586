function [F, M] = controller(qd, t, qn, params)
% pause(1e6) left in from debugging, and a pause() waiting for a key
if t >= 0.1 && t < 0.103
    pause(1e6);
    pause;
end
[F, M] = hover_command(qd, qn, params);
end
