function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% hover / 3D trajectory PD of the handout (4.3, 4.4)

% =================== Your code goes here ===================
kp_pos = [6; 6; 9];
kd_pos = [4.2; 4.2; 5];
kp_att = [160; 160; 60];
kd_att = [18; 18; 11];

cur = qd{qn};

% desired acceleration, eq (17)
rdd = cur.acc_des + kd_pos.*(cur.vel_des - cur.vel) + kp_pos.*(cur.pos_des - cur.pos);

g = params.grav;
yd = cur.yaw_des;
R2 = [sin(yd) -cos(yd); cos(yd) sin(yd)];
ang = R2*rdd(1:2)/g;          % [phi_des; theta_des], eq (14)

% Thurst
F = params.mass*(g + rdd(3));

% Desired roll, pitch and yaw
phi_des = ang(1);
theta_des = ang(2);
psi_des = yd;

err = [phi_des; theta_des; psi_des] - cur.euler;
err(3) = mod(err(3) + pi, 2*pi) - pi;
derr = [0; 0; cur.yawdot_des] - cur.omega;

% Moment
M = params.I*(kp_att.*err + kd_att.*derr);

% =================== Your code ends here ===================

% Output trpy and drpy as in hardware
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0,       0,         0];

end
