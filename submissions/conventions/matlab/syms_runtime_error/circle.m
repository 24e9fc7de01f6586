function desired_state = circle(t, qn)
% let matlab do the derivatives
syms tt
T = 10;
x = 5*cos(2*pi*tt/T);
y = 5*sin(2*pi*tt/T);
z = 2.5*tt/T;
p = [x; y; z];
v = diff(p, tt);
a = diff(v, tt);
t = min(t, T);
desired_state.pos = double(subs(p, tt, t));
desired_state.vel = double(subs(v, tt, t));
desired_state.acc = double(subs(a, tt, t));
desired_state.yaw = 0;
desired_state.yawdot = 0;
end
