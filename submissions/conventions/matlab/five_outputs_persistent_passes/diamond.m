function desired_state = diamond(t, qn)
% DIAMOND  four straight legs, 2 s each, stop at every corner
corner = [0, 0, 0; 0.25, sqrt(2), sqrt(2); 0.5, 0, 2*sqrt(2); 0.75, -sqrt(2), sqrt(2); 1, 0, 0]';
leg = 2;
desired_state.yaw = 0;
desired_state.yawdot = 0;
if t >= 4*leg        % the end (and t = Inf)
    desired_state.pos = corner(:, 5);
    desired_state.vel = zeros(3, 1);
    desired_state.acc = zeros(3, 1);
    return
end
i = floor(t/leg) + 1;
x = (t - (i-1)*leg)/leg;
d = corner(:, i+1) - corner(:, i);
desired_state.pos = corner(:, i) + d*(10*x^3 - 15*x^4 + 6*x^5);
desired_state.vel = d*(30*x^2 - 60*x^3 + 30*x^4)/leg;
desired_state.acc = d*(60*x - 180*x^2 + 120*x^3)/leg^2;
end
