function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% LQR position gains (computed once in nanoplus.m), PD attitude
x = qd{qn};
u = x.acc_des + params.Kd.*(x.vel_des - x.vel) + params.Kp.*(x.pos_des - x.pos);
F = params.mass*(params.grav + u(3));
R_yaw = [cos(x.yaw_des), sin(x.yaw_des); sin(x.yaw_des), -cos(x.yaw_des)];
rp = (R_yaw*u(1:2))/params.grav;           % [theta; phi] ... careful with the order
ang_des = [rp(2); rp(1); x.yaw_des];
e = ang_des - x.euler;
e(3) = atan2(sin(e(3)), cos(e(3)));
M = params.I*(params.Katt.*e + params.Kw.*([0; 0; x.yawdot_des] - x.omega));
trpy = [F, ang_des']; drpy = zeros(1, 4);
end
