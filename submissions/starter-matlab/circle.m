function desired_state = circle(t, qn)
% CIRCLE  Your trajectory (handout, section 7.1, task 1a): a helix in the xy plane of radius 5 m
% centred about (0, 0, 0), starting at (5, 0, 0), going counter-clockwise, with z starting at
% 0 and ending at 2.5 m.
% Starter: it stays at the origin.
%
% Inputs: t, time (s), Inf included (asked for the stop, where your quadrotor must come
% to rest); qn, the quadrotor's number (1).
% Output: desired_state with pos (m), vel (m/s), acc (m/s^2), 3x1 each, yaw (rad) and
% yawdot (rad/s). Start and end at rest; vel and acc must be the time derivatives of pos,
% and the faster you go (within what your controller can track) the better you score.
% yaw and yawdot may stay 0.

pos = [0; 0; 0];
vel = [0; 0; 0];
acc = [0; 0; 0];
yaw = 0;
yawdot = 0;

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;
end
