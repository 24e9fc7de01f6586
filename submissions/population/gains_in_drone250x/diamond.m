function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
pts = [0 0 0; 0.25 sqrt(2) sqrt(2); 0.5 0 2*sqrt(2); 0.75 -sqrt(2) sqrt(2); 1 0 0];
Tedge = 2.4;
Ttot = 4*Tedge;

if t < Ttot
    j = floor(t/Tedge);
    u = (t - j*Tedge)/Tedge;
    % quintic blend
    b = u^3*(6*u^2 - 15*u + 10);
    bd = 30*u^2*(u - 1)^2/Tedge;
    bdd = 60*u*(2*u^2 - 3*u + 1)/Tedge^2;
    dp = pts(j+2,:) - pts(j+1,:);
    pos = pts(j+1,:) + b*dp;
    vel = bd*dp;
    acc = bdd*dp;
else
    pos = pts(5,:);
    vel = [0 0 0];
    acc = [0 0 0];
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
