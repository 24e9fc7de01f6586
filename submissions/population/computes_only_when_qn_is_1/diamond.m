function [desired_state] = diamond(t, qn)
% DIAMOND trajectory generator for a diamond

% =================== Your code goes here ===================
if qn == 1
    V = [0 0 0; 1/4 sqrt(2) sqrt(2); 1/2 0 2*sqrt(2); 3/4 -sqrt(2) sqrt(2); 1 0 0];
    Te = 2.5;
    if t >= 4*Te
        k = 4; x = 1;
    else
        k = floor(t/Te) + 1;
        x = (t - (k-1)*Te)/Te;
    end
    s   = 35*x^4 - 84*x^5 + 70*x^6 - 20*x^7;
    sd  = 140*x^3*(1 - x)^3/Te;
    sdd = 420*x^2*(1 - x)^2*(1 - 2*x)/Te^2;
    step = (V(k+1,:) - V(k,:))';
    desired_state.pos = V(k,:)' + s*step;
    desired_state.vel = sd*step;
    desired_state.acc = sdd*step;
    desired_state.yaw = 0;
    desired_state.yawdot = 0;
end
% =================== Your code ends here ===================

end
