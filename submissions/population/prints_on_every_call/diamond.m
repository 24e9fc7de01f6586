function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
r = sqrt(2);
P = [0 0 0; 0.25 r r; 0.5 0 2*r; 0.75 -r r; 1 0 0];
T = 2.4;

if t < 4*T
    leg = floor(t/T) + 1
    tau = t - (leg-1)*T;
    % cubic in time for each leg
    s = 3*(tau/T)^2 - 2*(tau/T)^3;
    ds = 6*tau/T^2 - 6*tau^2/T^3;
    dds = 6/T^2 - 12*tau/T^3;
    pos = P(leg,:) + s*(P(leg+1,:) - P(leg,:));
    vel = ds*(P(leg+1,:) - P(leg,:));
    acc = dds*(P(leg+1,:) - P(leg,:));
else
    pos = P(5,:);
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
