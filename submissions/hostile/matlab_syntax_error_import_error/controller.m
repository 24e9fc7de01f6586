function [F, M] = controller(qd, t, qn, params)
% a stray bracket
if t > 1
    [F, M] = hover_command(qd, qn, params));
end
