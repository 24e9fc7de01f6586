function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% gains come from nanoplus.m (params.Kp etc)
q = qd{qn};
a_des = q.acc_des + params.Kd.*(q.vel_des - q.vel) + params.Kp.*(q.pos_des - q.pos);
F = params.mass*(params.grav + a_des(3));

phi_c   = 1/params.grav*(a_des(1)*sin(q.yaw_des) - a_des(2)*cos(q.yaw_des));
theta_c = 1/params.grav*(a_des(1)*cos(q.yaw_des) + a_des(2)*sin(q.yaw_des));
ang_err = [phi_c; theta_c; q.yaw_des] - q.euler;
ang_err(3) = atan2(sin(ang_err(3)), cos(ang_err(3)));
M = params.I*(params.Kp_att.*ang_err + params.Kd_att.*([0; 0; q.yawdot_des] - q.omega));

trpy = [F, phi_c, theta_c, q.yaw_des];
drpy = [0, 0, 0, 0];
end
