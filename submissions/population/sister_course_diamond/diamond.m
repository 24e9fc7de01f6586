function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond
% corners of the diamond (y,z): (0,0) (1,1) (0,2) (-1,1) and back, x goes 0 -> 1

% =================== Your code goes here ===================
% You have to set the pos, vel, acc, yaw and yawdot variables
way = [0    0  0;
       0.25 1  1;
       0.5  0  2;
       0.75 -1 1;
       1    0  0];
t_seg = 2;
tend = 4*t_seg;

if t < tend
    n = floor(t/t_seg) + 1;
    t0 = (n-1)*t_seg;
    % cubic a + b*tau + c*tau^2 + d*tau^3, rest to rest
    Acub = [1 0 0 0; 0 1 0 0; 1 t_seg t_seg^2 t_seg^3; 0 1 2*t_seg 3*t_seg^2];
    coef = Acub\[way(n,:); zeros(1,3); way(n+1,:); zeros(1,3)];
    tau = t - t0;
    pos = [1 tau tau^2 tau^3]*coef;
    vel = [0 1 2*tau 3*tau^2]*coef;
    acc = [0 0 2 6*tau]*coef;
else
    pos = way(end,:);
    vel = [0 0 0];
    acc = [0 0 0];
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
