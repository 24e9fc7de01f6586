function desired_state = diamond(t, qn)
% DIAMOND  Your trajectory (handout, section 7.1, task 1b): a "diamond helix" with corners at
% (0,0,0), (0,sqrt2,sqrt2), (0,0,2 sqrt2) and (0,-sqrt2,sqrt2) in the yz plane, while x goes
% from 0 to 1: it starts at (0,0,0) and ends at (1,0,0).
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
