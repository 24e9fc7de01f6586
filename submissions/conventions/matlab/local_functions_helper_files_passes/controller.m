function [F, M, trpy, drpy] = controller(qd, t, qn, params)
%CONTROLLER  uses my helper files saturate.m and angle_wrap.m

state = qd{qn};
[Kp, Kd, KpR, KdR] = gains();

acc = state.acc_des + Kd.*(state.vel_des - state.vel) + Kp.*(state.pos_des - state.pos);
F = params.mass*(params.grav + acc(3));

psi = state.yaw_des;
att_des = [ (acc(1)*sin(psi) - acc(2)*cos(psi))/params.grav ;
            (acc(1)*cos(psi) + acc(2)*sin(psi))/params.grav ;
            psi ];
att_des(1:2) = saturate(att_des(1:2), params.maxangle);
e = att_des - state.euler;
e(3) = angle_wrap(e(3));
M = params.I*(KpR.*e + KdR.*([0;0;state.yawdot_des] - state.omega));

trpy = [F, att_des'];
drpy = zeros(1,4);
end

function [Kp, Kd, KpR, KdR] = gains()
% local function: all the gains in one place
Kp = [7;7;10];
Kd = [4.5;4.5;6];
KpR = [150;150;40];
KdR = [14;14;8];
end
