function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond
% same trick as circle.m: exact position, differences for vel and acc

% =================== Your code goes here ===================
h = 0.02;

pos = diamond_at(t);
vel = (diamond_at(t) - diamond_at(t - h))/h;
acc = (vel - (diamond_at(t - h) - diamond_at(t - 2*h))/h)/h;

yaw = 0;
yawdot = 0;
% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end


function p = diamond_at(t)
corner = [0, 0, 0;
          0.25, sqrt(2), sqrt(2);
          0.5, 0, 2*sqrt(2);
          0.75, -sqrt(2), sqrt(2);
          1, 0, 0];
seg = 2.4;
if t <= 0
    p = corner(1,:)';
elseif t >= 4*seg
    p = corner(5,:)';
else
    n = floor(t/seg);
    x = t/seg - n;
    u = x^3*(10 - 15*x + 6*x^2);     % quintic 0 -> 1
    p = (corner(n+1,:) + u*(corner(n+2,:) - corner(n+1,:)))';
end
end
