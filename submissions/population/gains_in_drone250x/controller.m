function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des
% gains come in through params (set in drone250x.m)

% =================== Your code goes here ===================
kp = params.k(1:3)';
kd = params.k(4:6)';
kp_ang = params.k_angle(1:3)';
kd_ang = params.k_angle(4:6)';

e = qd{qn}.pos_des - qd{qn}.pos;
de = qd{qn}.vel_des - qd{qn}.vel;
acc = qd{qn}.acc_des + kd.*de + kp.*e;

% Desired roll, pitch and yaw
psi_des = qd{qn}.yaw_des;
phi_des = (acc(1)*sin(psi_des) - acc(2)*cos(psi_des))/params.grav;
theta_des = (acc(1)*cos(psi_des) + acc(2)*sin(psi_des))/params.grav;

% Thurst
F = params.mass*(params.grav + acc(3));

% Moment
e_ang = [phi_des; theta_des; psi_des] - qd{qn}.euler;
e_w = [0; 0; qd{qn}.yawdot_des] - qd{qn}.omega;
M = params.I*(kp_ang.*e_ang + kd_ang.*e_w);

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
