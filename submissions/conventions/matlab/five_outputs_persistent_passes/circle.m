function desired_state = circle(t, qn)
% circle.m -- helix. keeps the last state in a persistent so t = Inf gives the end point
persistent T_end
if isempty(T_end)
    T_end = 10;
end

if isinf(t)
    t = T_end;
end
tau = max(0, min(t, T_end))/T_end;

s = tau^3*(10 - 15*tau + 6*tau^2);
sd = 30*tau^2*(1 - tau)^2/T_end;
sdd = 60*tau*(1 - 3*tau + 2*tau^2)/T_end^2;

R = 5; H = 2.5; w = 2*pi;
desired_state.pos = [R*cos(w*s); R*sin(w*s); H*s];
desired_state.vel = [-R*w*sin(w*s)*sd; R*w*cos(w*s)*sd; H*sd];
desired_state.acc = [-R*w^2*cos(w*s)*sd^2 - R*w*sin(w*s)*sdd;
                     -R*w^2*sin(w*s)*sd^2 + R*w*cos(w*s)*sdd;
                     H*sdd];
desired_state.yaw = 0;
desired_state.yawdot = 0;
end
