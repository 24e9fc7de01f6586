function [F, M, trpy, drpy] = controller(qd, t, qn, params)
Kp = [7; 7; 10];
Kd = [4.5; 4.5; 6];
acc = qd{qn}.acc_des + Kd.*(qd{qn}.vel_des - qd{qn}.vel) + Kp.*(qd{qn}.pos_des - qd{qn}.pos;
F = params.mass*(params.grav + acc(3));
M = [0; 0; 0];
trpy = [0, 0, 0, 0];
drpy = [0, 0, 0, 0];
end
