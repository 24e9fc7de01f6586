function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
corners = [0 0 0;
           0.25 sqrt(2) sqrt(2);
           0.5 0 2*sqrt(2);
           0.75 -sqrt(2) sqrt(2);
           1 0 0];
dt = 2;   % seconds per side

if t >= 4*dt
    pos = corners(5,:)';
    vel = [0;0;0];
    acc = [0;0;0];
else
    k = floor(t/dt) + 1;          % which side
    tau = (t - (k-1)*dt)/dt;
    s   = 10*tau^3 - 15*tau^4 + 6*tau^5;
    sd  = (30*tau^2 - 60*tau^3 + 30*tau^4)/dt;
    sdd = (60*tau - 180*tau^2 + 120*tau^3)/dt^2;
    p0 = corners(k,:)';
    p1 = corners(k+1,:)';
    pos = p0 + (p1 - p0)*s;
    vel = (p1 - p0)*sd;
    acc = (p1 - p0)*sdd;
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
