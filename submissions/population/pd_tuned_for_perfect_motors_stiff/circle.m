function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle
% helix r = 5 about the z axis, one turn ccw, z 0 -> 2.5
% angle and height both follow a quintic (rest to rest) in time

% =================== Your code goes here ===================
T = 11;       % seconds for the whole helix
r = 5;
h = 2.5;

if t < T
    tau = t/T;
    s   = 10*tau^3 - 15*tau^4 + 6*tau^5;
    sd  = (30*tau^2 - 60*tau^3 + 30*tau^4)/T;
    sdd = (60*tau - 180*tau^2 + 120*tau^3)/T^2;
else
    s = 1;
    sd = 0;
    sdd = 0;
end

th   = 2*pi*s;
thd  = 2*pi*sd;
thdd = 2*pi*sdd;

pos = [r*cos(th); r*sin(th); h*s];
vel = [-r*sin(th)*thd; r*cos(th)*thd; h*sd];
acc = [-r*cos(th)*thd^2 - r*sin(th)*thdd;
       -r*sin(th)*thd^2 + r*cos(th)*thdd;
        h*sdd];
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
