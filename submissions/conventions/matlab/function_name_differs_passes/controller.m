function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% gains from nanoplus.m
me = qd{qn};
acc = me.acc_des + params.kv.*(me.vel_des - me.vel) + params.kx.*(me.pos_des - me.pos);
F = params.mass*(params.grav + acc(3));
c = cos(me.yaw_des); s = sin(me.yaw_des);
target = [(acc(1)*s - acc(2)*c)/params.grav; (acc(1)*c + acc(2)*s)/params.grav; me.yaw_des];
err = target - me.euler;
err(3) = atan2(sin(err(3)), cos(err(3)));
M = params.I*(params.kr.*err - params.kw.*(me.omega - [0; 0; me.yawdot_des]));
trpy = [F, target']; drpy = [0, 0, 0, 0];
end
