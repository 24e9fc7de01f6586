function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER  Your controller (handout, sections 4 and 7.1, task 2). Starter: it commands
% nothing, so the rotors slow to their minimum speed and the quadrotor falls from where it
% starts: the handout's check that the simulator works (section 7.2).
%
% Inputs:
%   qd{qn}  your quadrotor's state and desired state, 3x1 columns unless said:
%           pos (m), vel (m/s), euler = [roll; pitch; yaw] (rad, Z-X-Y as in equation 3),
%           omega = body rates [p; q; r] (rad/s), quat = [w; x; y; z],
%           pos_des (m), vel_des (m/s), acc_des (m/s^2), yaw_des (rad), yawdot_des (rad/s)
%   t       time (s)
%   qn      the quadrotor's number in qd (1)
%   params  mass (kg), grav (m/s^2), I and invI (kg m^2, 3x3, with off-diagonal terms),
%           arm_length (m), minF and maxF (total thrust limits, N), maxangle (rad),
%           kF (N/rpm^2), kM (N m/rpm^2), km (motor gain, 1/s: the rotors lag your
%           commands by about 1/km), and every field your nanoplus.m adds (gains)
% Outputs:
%   F       total thrust along the body's b3 (N)
%   M       body moment about b1, b2, b3 (N m, 3x1)
%   trpy, drpy  desired [thrust, roll, pitch, yaw] and their rates, for logging only
%
% Section 4.4 gives a PD position controller with acceleration feed-forward (equation 17)
% and equations (14)-(16) the desired roll and pitch it implies; equation (10) is the
% attitude controller that turns them into M.

F = 0;
M = [0; 0; 0];
trpy = [0, 0, 0, 0];
drpy = [0, 0, 0, 0];
end
