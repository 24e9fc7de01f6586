function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond
% each edge: trapezoid speed profile (accelerate, coast, brake)

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
q = sqrt(2);
corners = [0 0 0; .25 q q; .5 0 2*q; .75 -q q; 1 0 0];
te = 2.6;     % time for one edge
tr = 0.9;     % accel / decel time

yaw = 0;
yawdot = 0;

if t >= 4*te
    pos = corners(5,:);
    vel = zeros(1,3);
    acc = zeros(1,3);
else
    e = min(floor(t/te), 3) + 1;
    tl = t - (e-1)*te;
    v = 1/(te - tr);          % cruise speed of s
    a = v/tr;
    if tl < tr
        s = a*tl^2/2;  ds = a*tl;  dds = a;
    elseif tl <= te - tr
        s = a*tr^2/2 + v*(tl - tr);  ds = v;  dds = 0;
    else
        s = 1 - a*(te - tl)^2/2;  ds = a*(te - tl);  dds = -a;
    end
    p0 = corners(e,:);
    p1 = corners(e+1,:);
    pos = p0 + s*(p1 - p0);
    vel = ds*(p1 - p0);
    acc = dds*(p1 - p0);
end

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
