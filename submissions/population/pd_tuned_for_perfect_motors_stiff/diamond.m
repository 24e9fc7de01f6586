function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond
% four straight legs, each one a quintic rest-to-rest move

% =================== Your code goes here ===================
wp = [0     0        0;
      0.25  sqrt(2)  sqrt(2);
      0.5   0        2*sqrt(2);
      0.75 -sqrt(2)  sqrt(2);
      1     0        0];
T_leg = 2.3;

if t < 4*T_leg
    k = floor(t/T_leg) + 1;          % leg 1..4
    tau = (t - (k-1)*T_leg)/T_leg;
    s   = 10*tau^3 - 15*tau^4 + 6*tau^5;
    sd  = (30*tau^2 - 60*tau^3 + 30*tau^4)/T_leg;
    sdd = (60*tau - 180*tau^2 + 120*tau^3)/T_leg^2;
    d = (wp(k+1,:) - wp(k,:))';
    pos = wp(k,:)' + s*d;
    vel = sd*d;
    acc = sdd*d;
else
    pos = wp(5,:)';
    vel = [0;0;0];
    acc = [0;0;0];
end
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
