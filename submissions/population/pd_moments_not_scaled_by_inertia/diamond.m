function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
P = [0 0 0; 0.25 sqrt(2) sqrt(2); 0.5 0 2*sqrt(2); 0.75 -sqrt(2) sqrt(2); 1 0 0];
T = 2.5;      % per side
ta = 0.8;     % ramp time

if t >= 4*T
    pos = P(5,:);
    vel = [0 0 0];
    acc = [0 0 0];
else
    i = floor(t/T) + 1;
    tt = t - (i-1)*T;
    vm = 1/(T - ta);
    am = vm/ta;
    if tt < ta
        s = 0.5*am*tt^2; sd = am*tt; sdd = am;
    elseif tt < T - ta
        s = 0.5*am*ta^2 + vm*(tt - ta); sd = vm; sdd = 0;
    else
        s = 1 - 0.5*am*(T - tt)^2; sd = am*(T - tt); sdd = -am;
    end
    D = P(i+1,:) - P(i,:);
    pos = P(i,:) + s*D;
    vel = sd*D;
    acc = sdd*D;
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
