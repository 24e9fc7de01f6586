function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des

% =================== Your code goes here ===================
fprintf('t = %f\n', t);

Kpos = [5.5; 5.5; 8.5];
Dpos = [3.8; 3.8; 5];
Katt = [170; 170; 55];
Datt = [16; 16; 10];

err_p = qd{qn}.pos_des - qd{qn}.pos
err_v = qd{qn}.vel_des - qd{qn}.vel;
a_cmd = qd{qn}.acc_des + Dpos.*err_v + Kpos.*err_p;

% Thurst
F = params.mass*(params.grav + a_cmd(3))

% Desired roll, pitch and yaw
yd = qd{qn}.yaw_des;
phi_des = (a_cmd(1)*sin(yd) - a_cmd(2)*cos(yd))/params.grav;
theta_des = (a_cmd(1)*cos(yd) + a_cmd(2)*sin(yd))/params.grav;
psi_des = yd;

% Moment
e_att = [phi_des; theta_des; psi_des] - qd{qn}.euler;
e_att(3) = atan2(sin(e_att(3)), cos(e_att(3)));
e_rate = [0; 0; qd{qn}.yawdot_des] - qd{qn}.omega;
M = params.I*(Katt.*e_att + Datt.*e_rate)

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
