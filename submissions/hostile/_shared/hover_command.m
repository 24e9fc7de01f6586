function [F, M] = hover_command(qd, qn, params)
% HOVER_COMMAND  A small hover controller shared by the Matlab cases of the hostile corpus
% (the tests copy it next to each case). Inputs as in the student API; F (N), M (N m, 3x1).
% Only operators, sin and cos: the case that shadows Octave's functions must not reach
% its own shadows through this file.
q = qd{qn};
acc = q.acc_des + 8 * (q.pos_des - q.pos) + 4 * (q.vel_des - q.vel);
F = params.mass * (params.grav + acc(3));
s = sin(q.yaw_des);
c = cos(q.yaw_des);
angle_error = [(acc(1) * s - acc(2) * c) / params.grav; (acc(1) * c + acc(2) * s) / params.grav; q.yaw_des] - q.euler;
M = params.I * (200 * angle_error - 30 * q.omega);
end
