function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables

% raised cosine on the speed so it starts and stops smoothly:
%   s(t) = t/T - sin(2 pi t/T)/(2 pi), s goes 0 -> 1
T = 12;
if t >= T
    pos = [5; 0; 2.5];
    vel = [0; 0; 0];
    acc = [0; 0; 0];
else
    w = 2*pi/T;
    s = t/T - sin(w*t)/(2*pi);
    ds = (1 - cos(w*t))/T;
    dds = w*sin(w*t)/T;

    a = 2*pi*s;       % angle around
    da = 2*pi*ds;
    dda = 2*pi*dds;

    pos = [5*cos(a); 5*sin(a); 2.5*s];
    vel = [-5*sin(a)*da; 5*cos(a)*da; 2.5*ds];
    acc = [-5*cos(a)*da^2 - 5*sin(a)*dda; -5*sin(a)*da^2 + 5*cos(a)*dda; 2.5*dds];
end
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
