function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
%   position PD + attitude PD (handout section 4.3 / 4.4)

% =================== Your code goes here ===================

% gains
Kp = [7; 7; 10];
Kd = [4.5; 4.5; 6];
Kp_att = [150; 150; 40];
Kd_att = [14; 14; 8];

% commanded acceleration, eq (17)
acc_cmd = qd{qn}.acc_des + Kd.*(qd{qn}.vel_des - qd{qn}.vel) + Kp.*(qd{qn}.pos_des - qd{qn}.pos);

% thrust
F = params.mass*(params.grav + acc_cmd(3));

% desired roll and pitch, eq (14)
psi_des = qd{qn}.yaw_des;
phi_des   = (acc_cmd(1)*sin(psi_des) - acc_cmd(2)*cos(psi_des))/params.grav;
theta_des = (acc_cmd(1)*cos(psi_des) + acc_cmd(2)*sin(psi_des))/params.grav;

% dont tilt too far
phi_des = max(min(phi_des, params.maxangle), -params.maxangle);
theta_des = max(min(theta_des, params.maxangle), -params.maxangle);

% attitude error (wrap yaw)
e_ang = [phi_des; theta_des; psi_des] - qd{qn}.euler;
e_ang(3) = atan2(sin(e_ang(3)), cos(e_ang(3)));
pqr_des = [0; 0; qd{qn}.yawdot_des];

% moment, eq (10)
M = params.I*(Kp_att.*e_ang + Kd_att.*(pqr_des - qd{qn}.omega));

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0, 0, 0];

end
