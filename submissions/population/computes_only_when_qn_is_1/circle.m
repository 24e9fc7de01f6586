function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle
% 7th order smoothstep (zero vel, acc, jerk at both ends)

% =================== Your code goes here ===================
if qn == 1
    Tc = 12;
    if t >= Tc
        x = 1;
    else
        x = t/Tc;
    end
    s   = 35*x^4 - 84*x^5 + 70*x^6 - 20*x^7;
    sd  = 140*x^3*(1 - x)^3/Tc;
    sdd = 420*x^2*(1 - x)^2*(1 - 2*x)/Tc^2;

    a = 2*pi*s;  ad = 2*pi*sd;  add = 2*pi*sdd;
    desired_state.pos = [5*cos(a); 5*sin(a); 2.5*s];
    desired_state.vel = [-5*sin(a)*ad; 5*cos(a)*ad; 2.5*sd];
    desired_state.acc = [-5*(cos(a)*ad^2 + sin(a)*add); 5*(cos(a)*add - sin(a)*ad^2); 2.5*sdd];
    desired_state.yaw = 0;
    desired_state.yawdot = 0;
end
% =================== Your code ends here ===================

end
