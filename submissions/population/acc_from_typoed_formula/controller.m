function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des

% =================== Your code goes here ===================

Kp = [5.5; 5.5; 8];
Kd = [3.8; 3.8; 4.8];
Kp_rp = 180; Kd_rp = 17;
Kp_yaw = 50;  Kd_yaw = 9;

ddr = qd{qn}.acc_des + Kd.*(qd{qn}.vel_des - qd{qn}.vel) + Kp.*(qd{qn}.pos_des - qd{qn}.pos);

% Thurst
F = params.mass*(params.grav + ddr(3));

% Desired roll, pitch and yaw
psi_des = qd{qn}.yaw_des;
phi_des = (ddr(1)*sin(psi_des) - ddr(2)*cos(psi_des))/params.grav;
theta_des = (ddr(1)*cos(psi_des) + ddr(2)*sin(psi_des))/params.grav;

u2 = zeros(3,1);
u2(1) = Kp_rp*(phi_des - qd{qn}.euler(1)) - Kd_rp*qd{qn}.omega(1);
u2(2) = Kp_rp*(theta_des - qd{qn}.euler(2)) - Kd_rp*qd{qn}.omega(2);
u2(3) = Kp_yaw*(psi_des - qd{qn}.euler(3)) + Kd_yaw*(qd{qn}.yawdot_des - qd{qn}.omega(3));

% Moment
M = params.I*u2;

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
