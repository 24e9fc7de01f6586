function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
T = 11;
if t < T
    % progress with a 1 - cos speed profile
    s = (t - T/(2*pi)*sin(2*pi*t/T))/T;
    sd = (1 - cos(2*pi*t/T))/T;
    sdd = 2*pi/T^2*sin(2*pi*t/T);
else
    s = 1; sd = 0; sdd = 0;
end
ct = cos(2*pi*s);
st = sin(2*pi*s);
w = 2*pi*sd;
wd = 2*pi*sdd;

pos = [5*ct; 5*st; 2.5*s];
vel = [-5*st*w; 5*ct*w; 2.5*sd];
acc = [-5*ct*w^2 - 5*st*wd; -5*st*w^2 + 5*ct*wd; 2.5*sdd];
yaw = 0;
yawdot = 0;
% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
