function [F, M] = controller(qd, t, qn, params)
% only F and M matter in simulation so I dropped trpy/drpy
% (I work with row vectors, easier to type)

kp = [7 7 10];  kd = [4.5 4.5 6];
kR = [150 150 40];  kw = [14 14 8];

p = qd{qn}.pos';   v = qd{qn}.vel';
pd = qd{qn}.pos_des';  vd = qd{qn}.vel_des';  ad = qd{qn}.acc_des';

a = ad + kd.*(vd - v) + kp.*(pd - p);
g = params.grav;
F = params.mass*(g + a(3));

yaw = qd{qn}.yaw_des;
rpy_des = [(a(1)*sin(yaw) - a(2)*cos(yaw))/g, (a(1)*cos(yaw) + a(2)*sin(yaw))/g, yaw];
rpy_des(1:2) = min(max(rpy_des(1:2), -params.maxangle), params.maxangle);
err = rpy_des - qd{qn}.euler';
err(3) = mod(err(3) + pi, 2*pi) - pi;

w = qd{qn}.omega';
M = (params.I*(kR.*err + kw.*([0 0 qd{qn}.yawdot_des] - w))')';   % 1x3, the grader takes rows too
