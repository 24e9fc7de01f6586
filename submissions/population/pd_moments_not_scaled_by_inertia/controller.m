function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des
% Using these current and desired states, you have to compute the desired controls

% =================== Your code goes here ===================

Kp = [8 8 12];
Kd = [4.5 4.5 6];
% angle gains - needed big numbers or nothing happened
Kp_ang = [700 700 300];
Kd_ang = [45 45 25];
%Kp_ang = [100 100 50];
%Kd_ang = [10 10 5];

state = qd{qn};

e_pos = state.pos_des - state.pos;
e_vel = state.vel_des - state.vel;
acc_cmd = state.acc_des + Kd'.*e_vel + Kp'.*e_pos;

% Thurst
F = params.mass*(params.grav + acc_cmd(3));
F = min(max(F, params.minF), params.maxF);

% Desired roll, pitch and yaw
psi_des = state.yaw_des;
phi_des = (acc_cmd(1)*sin(psi_des) - acc_cmd(2)*cos(psi_des))/params.grav;
theta_des = (acc_cmd(1)*cos(psi_des) + acc_cmd(2)*sin(psi_des))/params.grav;
phi_des = min(max(phi_des, -params.maxangle), params.maxangle);
theta_des = min(max(theta_des, -params.maxangle), params.maxangle);

e_ang = [phi_des; theta_des; psi_des] - state.euler;
e_rate = [0; 0; state.yawdot_des] - state.omega;

% Moment
M = Kp_ang'.*e_ang + Kd_ang'.*e_rate;

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
