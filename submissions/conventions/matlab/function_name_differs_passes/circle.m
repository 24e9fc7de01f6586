function desired_state = circle5(t, qn)
% copied from my phase 1 file circle5.m and renamed the file, not the function
t_total = 10;
if t >= t_total
    t = t_total;
end
x = t/t_total;
s = x^3*(6*x^2 - 15*x + 10);
sdot = x^2*(30*x^2 - 60*x + 30)/t_total;
sddot = x*(120*x^2 - 180*x + 60)/t_total^2;
desired_state.pos = [5*cos(2*pi*s); 5*sin(2*pi*s); 2.5*s];
desired_state.vel = [-10*pi*sin(2*pi*s)*sdot; 10*pi*cos(2*pi*s)*sdot; 2.5*sdot];
desired_state.acc = [-20*pi^2*cos(2*pi*s)*sdot^2 - 10*pi*sin(2*pi*s)*sddot;
                     -20*pi^2*sin(2*pi*s)*sdot^2 + 10*pi*cos(2*pi*s)*sddot;
                     2.5*sddot];
desired_state.yaw = 0;
desired_state.yawdot = 0;
end
