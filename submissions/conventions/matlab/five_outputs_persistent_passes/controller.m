function [F, M, trpy, drpy, info] = controller(qd, t, qn, params)
% PD + a little integral on position (persistent state), 5th output for my plots

persistent t_prev e_int
if isempty(t_prev)
    t_prev = t;
    e_int = zeros(3,1);
end
dt = t - t_prev;
t_prev = t;

s = qd{qn};
e_p = s.pos_des - s.pos;
e_v = s.vel_des - s.vel;
e_int = e_int + e_p*dt;
e_int = max(min(e_int, 0.5), -0.5);   % anti windup

Kp = diag([7 7 10]); Kd = diag([4.5 4.5 6]); Ki = diag([0.3 0.3 0.5]);
a = s.acc_des + Kd*e_v + Kp*e_p + Ki*e_int;

F = params.mass*(params.grav + a(3));
ph = (a(1)*sin(s.yaw_des) - a(2)*cos(s.yaw_des))/params.grav;
th = (a(1)*cos(s.yaw_des) + a(2)*sin(s.yaw_des))/params.grav;

e_R = [ph; th; s.yaw_des] - s.euler;
e_R(3) = atan2(sin(e_R(3)), cos(e_R(3)));
M = params.I*(diag([150 150 40])*e_R + diag([14 14 8])*([0; 0; s.yawdot_des] - s.omega));

trpy = [F ph th s.yaw_des];
drpy = [0 0 0 0];
info = struct('e_int', e_int, 'dt', dt);
end
