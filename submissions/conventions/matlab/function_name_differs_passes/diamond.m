function desired_state = diamond_traj(t, qn)
% the function name is wrong but matlab uses the file name anyway
pts = [0, 0, 0; 0.25, 1.4142, 1.4142; 0.5, 0, 2.8284; 0.75, -1.4142, 1.4142; 1, 0, 0];
leg_time = 2;
n = min(floor(t/leg_time), 3);
x = min((t - n*leg_time)/leg_time, 1);
a = pts(n + 1, :)';
b = pts(n + 2, :)';
desired_state.pos = a + (b - a)*(10*x^3 - 15*x^4 + 6*x^5);
desired_state.vel = (b - a)*(30*x^2 - 60*x^3 + 30*x^4)/leg_time;
desired_state.acc = (b - a)*(60*x - 180*x^2 + 120*x^3)/leg_time^2;
desired_state.yaw = 0;
desired_state.yawdot = 0;
end
