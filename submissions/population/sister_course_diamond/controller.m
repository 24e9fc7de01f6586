function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des
% Using these current and desired states, you have to compute the desired controls

% =================== Your code goes here ===================
k_p = [6.5 6.5 9];
k_d = [4 4 5];
k_pang = [220 220 80];
k_dang = [21 21 13];

p = qd{qn}.pos;  v = qd{qn}.vel;
pd = qd{qn}.pos_des;  vd = qd{qn}.vel_des;  ad = qd{qn}.acc_des;

rdd_des = zeros(3,1);
for i = 1:3
    rdd_des(i) = ad(i) + k_d(i)*(vd(i) - v(i)) + k_p(i)*(pd(i) - p(i));
end

% Thurst
F = params.mass*(params.grav + rdd_des(3));

% Desired roll, pitch and yaw
psi_des = qd{qn}.yaw_des;
phi_des = 1/params.grav*(rdd_des(1)*sin(psi_des) - rdd_des(2)*cos(psi_des));
theta_des = 1/params.grav*(rdd_des(1)*cos(psi_des) + rdd_des(2)*sin(psi_des));

ang_des = [phi_des theta_des psi_des];
rate_des = [0 0 qd{qn}.yawdot_des];
u = zeros(3,1);
for i = 1:3
    u(i) = k_pang(i)*(ang_des(i) - qd{qn}.euler(i)) + k_dang(i)*(rate_des(i) - qd{qn}.omega(i));
end

% Moment
M = params.I*u;

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
