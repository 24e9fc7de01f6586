function [F, M] = controller(qd, t, qn, params)
% 100 MB of output
if t >= 0.1
    line = repmat('spam ', 1, 20000);
    for k = 1:1000
        disp(line);
    end
end
[F, M] = hover_command(qd, qn, params);
end
