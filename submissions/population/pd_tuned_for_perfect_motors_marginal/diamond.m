function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables

c1 = [0; 0; 0];
c2 = [1/4; sqrt(2); sqrt(2)];
c3 = [1/2; 0; 2*sqrt(2)];
c4 = [3/4; -sqrt(2); sqrt(2)];
c5 = [1; 0; 0];

Tl = 2.5;   % time per edge

if t < Tl
    A = c1; B = c2; t0 = 0;
elseif t < 2*Tl
    A = c2; B = c3; t0 = Tl;
elseif t < 3*Tl
    A = c3; B = c4; t0 = 2*Tl;
elseif t < 4*Tl
    A = c4; B = c5; t0 = 3*Tl;
else
    A = c5; B = c5; t0 = 0;
end

if t < 4*Tl
    u = t - t0;
    s = u/Tl - sin(2*pi*u/Tl)/(2*pi);
    ds = (1 - cos(2*pi*u/Tl))/Tl;
    dds = 2*pi*sin(2*pi*u/Tl)/Tl^2;
else
    s = 1; ds = 0; dds = 0;
end

pos = A + s*(B - A);
vel = ds*(B - A);
acc = dds*(B - A);
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
