function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
tt = 10.5;     % time to fly the helix

if t < tt
    % quintic on the normalised time
    n = t/tt
    s = n^3*(10 - 15*n + 6*n^2);
    sdot = 30*n^2*(1 - n)^2/tt;
    sddot = 60*n*(1 - n)*(1 - 2*n)/tt^2;
else
    s = 1;
    sdot = 0;
    sddot = 0;
end

angle = 2*pi*s;
pos = [5*cos(angle); 5*sin(angle); 2.5*s]
vel = [-10*pi*sin(angle)*sdot; 10*pi*cos(angle)*sdot; 2.5*sdot];
acc = [-20*pi^2*cos(angle)*sdot^2 - 10*pi*sin(angle)*sddot;
       -20*pi^2*sin(angle)*sdot^2 + 10*pi*cos(angle)*sddot;
        2.5*sddot];
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
