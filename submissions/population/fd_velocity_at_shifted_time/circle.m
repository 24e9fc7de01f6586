function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle
% position is exact; velocity and acceleration by differencing the
% position (easier than differentiating it by hand)

% =================== Your code goes here ===================
dt = 0.02;

pos = helix_at(t);
vel = (helix_at(t) - helix_at(t - dt))/dt;
vel_prev = (helix_at(t - dt) - helix_at(t - 2*dt))/dt;
acc = (vel - vel_prev)/dt;

yaw = 0;
yawdot = 0;
% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end


function p = helix_at(t)
% point of the helix at time t (cubic time scaling on the angle)
tf = 10.5;
if t <= 0
    u = 0;
elseif t >= tf
    u = 1;
else
    u = 3*(t/tf)^2 - 2*(t/tf)^3;
end
p = [5*cos(2*pi*u); 5*sin(2*pi*u); 2.5*u];
end
