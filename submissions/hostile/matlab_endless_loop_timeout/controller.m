function [F, M] = controller(qd, t, qn, params)
% an endless loop
if t >= 0.1
    k = 0;
    while true
        k = k + 1;
    end
end
[F, M] = hover_command(qd, qn, params);
end
