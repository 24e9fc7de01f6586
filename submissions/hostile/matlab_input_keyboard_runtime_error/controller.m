function [F, M] = controller(qd, t, qn, params)
% ask the user, then drop into the debugger
if t >= 0.1
    keyboard;
    gain = input('gain? ');
end
[F, M] = hover_command(qd, qn, params);
end
