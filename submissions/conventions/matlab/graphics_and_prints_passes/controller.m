function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% controller with my debugging plots still in (forgot to take them out)
persistent h k
if isempty(k)
    k = 0;
    figure(1); clf; hold on; grid on;
    h = plot3(0, 0, 0, 'r.');
    xlabel('x'); ylabel('y'); zlabel('z'); title('quad');
end
k = k + 1;

pos = qd{qn}.pos;
a = qd{qn}.acc_des + [4.5;4.5;6].*(qd{qn}.vel_des - qd{qn}.vel) + [7;7;10].*(qd{qn}.pos_des - pos);
F = params.mass*(params.grav + a(3));
y = qd{qn}.yaw_des;
des = [(a(1)*sin(y) - a(2)*cos(y))/params.grav; (a(1)*cos(y) + a(2)*sin(y))/params.grav; y];
e = des - qd{qn}.euler;
e(3) = atan2(sin(e(3)), cos(e(3)));
M = params.I*([150;150;40].*e + [14;14;8].*([0;0;qd{qn}.yawdot_des] - qd{qn}.omega));

if mod(k, 250) == 0
    fprintf('t = %.2f  z = %.3f  F = %.3f\n', t, pos(3), F);
    plot3(pos(1), pos(2), pos(3), 'b.');
    drawnow;
end
trpy = [F, des']; drpy = [0, 0, 0, 0];
end
