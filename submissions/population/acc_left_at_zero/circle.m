function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
pos = zeros(3,1);
vel = zeros(3,1);
acc = zeros(3,1);
yaw = 0;
yawdot = 0;

radius = 5;
height = 2.5;
T = 10;

[s, sd] = cubic_step(t, T);
theta = 2*pi*s;
theta_dot = 2*pi*sd;

pos(1) = radius*cos(theta);
pos(2) = radius*sin(theta);
pos(3) = height*s;
vel(1) = -radius*sin(theta)*theta_dot;
vel(2) = radius*cos(theta)*theta_dot;
vel(3) = height*sd;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
