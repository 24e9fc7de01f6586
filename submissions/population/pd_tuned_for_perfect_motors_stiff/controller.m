function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% PD from the handout: position loop eq 17 -> desired roll/pitch eq 14,
% attitude loop eq 10. Gains from natural frequency + damping ratio,
% motors taken as perfect (handout 3.3, "first approximation").

% ---- gains ----
% outer loop
wn_xy = 3.0;  zeta_xy = 0.9;
wn_z  = 3.5;  zeta_z  = 0.9;
% inner loop, has to be a lot faster than the outer one (sec 4.3)
%wn_att = 20;  zeta_att = 0.7;   % too slow, helix cut the corner
%wn_att = 35;  zeta_att = 0.7;
wn_att = 50;  zeta_att = 0.7;
wn_yaw = 20;  zeta_yaw = 0.8;

Kp = [wn_xy^2; wn_xy^2; wn_z^2];
Kd = [2*zeta_xy*wn_xy; 2*zeta_xy*wn_xy; 2*zeta_z*wn_z];
Kp_att = [wn_att^2; wn_att^2; wn_yaw^2];
Kd_att = [2*zeta_att*wn_att; 2*zeta_att*wn_att; 2*zeta_yaw*wn_yaw];

% =================== Your code goes here ===================
g = params.grav;
m = params.mass;

ep = qd{qn}.pos_des - qd{qn}.pos;
ev = qd{qn}.vel_des - qd{qn}.vel;
r_ddot_des = qd{qn}.acc_des + Kd.*ev + Kp.*ep;

psi_T = qd{qn}.yaw_des;

% Thrust
F = m*(g + r_ddot_des(3));

% Desired roll, pitch and yaw (eq 14, 16)
phi_des   = (r_ddot_des(1)*sin(psi_T) - r_ddot_des(2)*cos(psi_T))/g;
theta_des = (r_ddot_des(1)*cos(psi_T) + r_ddot_des(2)*sin(psi_T))/g;
psi_des   = psi_T;

euler_des = [phi_des; theta_des; psi_des];
pqr_des = [0; 0; qd{qn}.yawdot_des];   % eq 15

e_ang = euler_des - qd{qn}.euler;
% keep yaw error in -pi..pi
if e_ang(3) > pi
    e_ang(3) = e_ang(3) - 2*pi;
elseif e_ang(3) < -pi
    e_ang(3) = e_ang(3) + 2*pi;
end

% Moment
M = params.I*(Kp_att.*e_ang + Kd_att.*(pqr_des - qd{qn}.omega));

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
