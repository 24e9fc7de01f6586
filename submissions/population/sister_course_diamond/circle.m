function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
tfinal = 10.5;
rad = 5;
zf = 2.5;

[s, ds, dds] = quintic(t, tfinal);

phi = 2*pi*s;
pos = [rad*cos(phi); rad*sin(phi); zf*s];
vel = [-rad*sin(phi); rad*cos(phi); zf/(2*pi)]*2*pi*ds;
acc = [-rad*cos(phi); -rad*sin(phi); 0]*(2*pi*ds)^2 + [-rad*sin(phi); rad*cos(phi); zf/(2*pi)]*2*pi*dds;
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end

function [s, ds, dds] = quintic(t, T)
if t >= T
    s = 1; ds = 0; dds = 0;
    return
end
x = t/T;
s = 6*x^5 - 15*x^4 + 10*x^3;
ds = (30*x^4 - 60*x^3 + 30*x^2)/T;
dds = (120*x^3 - 180*x^2 + 60*x)/T^2;
end
