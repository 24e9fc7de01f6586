function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des

% =================== Your code goes here ===================

% gains: [x y z]
kp = diag([7 7 10]);
kd = diag([4 4 5.5]);
% roll pitch yaw
kp_a = diag([200 200 70]);
kd_a = diag([20 20 12]);

pos = qd{qn}.pos;
vel = qd{qn}.vel;

a_des = qd{qn}.acc_des + kd*(qd{qn}.vel_des - vel) + kp*(qd{qn}.pos_des - pos);

psi_t = qd{qn}.yaw_des;
g = params.grav;

% Desired roll, pitch and yaw
phi_des   = (a_des(1)*sin(psi_t) - a_des(2)*cos(psi_t))/g;
theta_des = (a_des(1)*cos(psi_t) + a_des(2)*sin(psi_t))/g;
psi_des   = psi_t;

dpsi = psi_des - qd{qn}.euler(3);
while dpsi > pi
    dpsi = dpsi - 2*pi;
end
while dpsi < -pi
    dpsi = dpsi + 2*pi;
end
e = [phi_des - qd{qn}.euler(1); theta_des - qd{qn}.euler(2); dpsi];
edot = [0; 0; qd{qn}.yawdot_des] - qd{qn}.omega;

% Thurst
F = params.mass*(g + a_des(3));

% Moment
M = params.I*(kp_a*e + kd_a*edot);

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
