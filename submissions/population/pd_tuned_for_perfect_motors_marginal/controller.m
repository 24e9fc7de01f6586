function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des

% =================== Your code goes here ===================

% position gains (soft, helix still tracks fine with the feedforward)
kpx = 4;   kdx = 3;
kpy = 4;   kdy = 3;
kpz = 5.2; kdz = 3.6;

% attitude gains, raised until the roll step in the sim stopped overshooting
% kp_phi = 150; kd_phi = 12;
% kp_phi = 300; kd_phi = 25;
kp_phi = 400; kd_phi = 22;
kp_theta = kp_phi; kd_theta = kd_phi;
kp_psi = 100; kd_psi = 15;

x = qd{qn}.pos(1); y = qd{qn}.pos(2); z = qd{qn}.pos(3);
vx = qd{qn}.vel(1); vy = qd{qn}.vel(2); vz = qd{qn}.vel(3);

% commanded accelerations (eq 17)
r1dd = qd{qn}.acc_des(1) + kdx*(qd{qn}.vel_des(1) - vx) + kpx*(qd{qn}.pos_des(1) - x);
r2dd = qd{qn}.acc_des(2) + kdy*(qd{qn}.vel_des(2) - vy) + kpy*(qd{qn}.pos_des(2) - y);
r3dd = qd{qn}.acc_des(3) + kdz*(qd{qn}.vel_des(3) - vz) + kpz*(qd{qn}.pos_des(3) - z);

g = params.grav;
psiT = qd{qn}.yaw_des;

% Desired roll, pitch and yaw
phi_des = 1/g*(r1dd*sin(psiT) - r2dd*cos(psiT));
theta_des = 1/g*(r1dd*cos(psiT) + r2dd*sin(psiT));
psi_des = psiT;

phi = qd{qn}.euler(1);
theta = qd{qn}.euler(2);
psi = qd{qn}.euler(3);
p = qd{qn}.omega(1);
q = qd{qn}.omega(2);
r = qd{qn}.omega(3);

% Thurst
F = params.mass*(g + r3dd);

% Moment (eq 10)
u2 = [kp_phi*(phi_des - phi) + kd_phi*(0 - p);
      kp_theta*(theta_des - theta) + kd_theta*(0 - q);
      kp_psi*(psi_des - psi) + kd_psi*(qd{qn}.yawdot_des - r)];
M = params.I*u2;

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
