function desired_state = circle(t, qn)
% helix, radius 5, z 0 -> 2.5, one turn ccw. row vectors everywhere
tf = 10;
t = min(t, tf);            % handles Inf too
u = t/tf;
s = 6*u^5 - 15*u^4 + 10*u^3;
ds = (30*u^4 - 60*u^3 + 30*u^2)/tf;
dds = (120*u^3 - 180*u^2 + 60*u)/tf^2;
ang = 2*pi*s;
desired_state.pos = [5*cos(ang), 5*sin(ang), 2.5*s];
desired_state.vel = [-5*sin(ang)*2*pi*ds, 5*cos(ang)*2*pi*ds, 2.5*ds];
desired_state.acc = [-5*cos(ang)*(2*pi*ds)^2 - 5*sin(ang)*2*pi*dds, ...
                     -5*sin(ang)*(2*pi*ds)^2 + 5*cos(ang)*2*pi*dds, 2.5*dds];
desired_state.yaw = 0;
desired_state.yawdot = 0;
