function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle

% =================== Your code goes here ===================
T = 10;          % time to go around once
r = 5;           % radius
h = 2.5;         % height gained

if t > T
    t = T;       % also catches t = Inf
end

% quintic time scaling s(t): 0 -> 1 with zero vel and acc at both ends
s   = 10*(t/T)^3 - 15*(t/T)^4 + 6*(t/T)^5;
sd  = (30*(t/T)^2 - 60*(t/T)^3 + 30*(t/T)^4)/T;
sdd = (60*(t/T) - 180*(t/T)^2 + 120*(t/T)^3)/T^2;

th = 2*pi*s;  thd = 2*pi*sd;  thdd = 2*pi*sdd;

pos = [r*cos(th); r*sin(th); h*s];
vel = [-r*sin(th)*thd; r*cos(th)*thd; h*sd];
acc = [-r*(cos(th)*thd^2 + sin(th)*thdd); -r*(sin(th)*thd^2 - cos(th)*thdd); h*sdd];
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
