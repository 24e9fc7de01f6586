function desired_state = circle(t, qn)
% helix
if t == 0
    disp('circle: starting the helix');
end
T = 10;
if t > T, t = T; end
u = t / T;
s = 10*u^3 - 15*u^4 + 6*u^5;
sd = (30*u^2 - 60*u^3 + 30*u^4) / T;
sdd = (60*u - 180*u^2 + 120*u^3) / T^2;
k = 2*pi;
desired_state.pos = [5*cos(k*s); 5*sin(k*s); 2.5*s];
desired_state.vel = [-5*k*sin(k*s)*sd; 5*k*cos(k*s)*sd; 2.5*sd];
desired_state.acc = [-5*k^2*cos(k*s)*sd^2 - 5*k*sin(k*s)*sdd; -5*k^2*sin(k*s)*sd^2 + 5*k*cos(k*s)*sdd; 2.5*sdd];
desired_state.yaw = 0; desired_state.yawdot = 0;
