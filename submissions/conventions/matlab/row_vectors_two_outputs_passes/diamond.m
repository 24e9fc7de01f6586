function desired_state = diamond(t, qn)
% diamond in yz, x from 0 to 1. rows again
P = [0 0 0; 1/4 sqrt(2) sqrt(2); 1/2 0 2*sqrt(2); 3/4 -sqrt(2) sqrt(2); 1 0 0];
T = 2;
seg = min(floor(t/T), 3);          % Inf -> 3, handled below
u = min((t - seg*T)/T, 1);         % Inf -> 1
s = 6*u^5 - 15*u^4 + 10*u^3;
ds = (30*u^4 - 60*u^3 + 30*u^2)/T;
dds = (120*u^3 - 180*u^2 + 60*u)/T^2;
d = P(seg+2,:) - P(seg+1,:);
desired_state.pos = P(seg+1,:) + d*s;
desired_state.vel = d*ds;
desired_state.acc = d*dds;
desired_state.yaw = 0;
desired_state.yawdot = 0;
