function desired_state = diamond(t, qn)
% waypoints, 2 seconds between each
waypoints = [0 0 0;
             0.25 sqrt(2) sqrt(2);
             0.5 0 2*sqrt(2);
             0.75 -sqrt(2) sqrt(2);
             1 0 0];
if isinf(t)
    t = 8;
end
i = floor(t/2) + 1;
tau = t/2 - (i - 1);
p0 = waypoints(i, :)';
p1 = waypoints(i + 1, :)';
desired_state.pos = p0 + (p1 - p0)*(3*tau^2 - 2*tau^3);
desired_state.vel = (p1 - p0)*(6*tau - 6*tau^2)/2;
desired_state.acc = (p1 - p0)*(6 - 12*tau)/4;
desired_state.yaw = 0;
desired_state.yawdot = 0;
end
