function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
pos = zeros(3,1);
vel = zeros(3,1);
acc = zeros(3,1);
yaw = 0;
yawdot = 0;

r2 = sqrt(2);
pts = [0 0 0; 1/4 r2 r2; 1/2 0 2*r2; 3/4 -r2 r2; 1 0 0]';
dur = 2.5;

if t < 4*dur
    leg = floor(t/dur) + 1;
    [s, sd] = cubic_step(t - (leg-1)*dur, dur);
    pos = pts(:,leg) + s*(pts(:,leg+1) - pts(:,leg));
    vel = sd*(pts(:,leg+1) - pts(:,leg));
else
    pos = pts(:,5);
end

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
