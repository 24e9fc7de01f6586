function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle
% quintic s(t) from 0 to 1 (zero vel and acc at both ends), coefficients
% from the 6x6 boundary condition system; angle = 2*pi*s, z = 2.5*s

% =================== Your code goes here ===================
tf = 10;

A = [1 0 0 0 0 0;
     0 1 0 0 0 0;
     0 0 2 0 0 0;
     1 tf tf^2 tf^3 tf^4 tf^5;
     0 1 2*tf 3*tf^2 4*tf^3 5*tf^4;
     0 0 2 6*tf 12*tf^2 20*tf^3];
b = [0; 0; 0; 1; 0; 0];
c = A\b;

if t <= tf
    s   = c(1) + c(2)*t + c(3)*t^2 + c(4)*t^3 + c(5)*t^4 + c(6)*t^5;
    sd  = c(2) + 2*c(3)*t + 3*c(4)*t^2 + 4*c(5)*t^3 + 5*c(6)*t^4;
    sdd = 2*c(3) + 6*c(4)*t + 12*c(5)*t^2 + 20*c(6)*2^3;
else
    s = 1;
    sd = 0;
    sdd = 0;
end

th = 2*pi*s;
w = 2*pi*sd;
al = 2*pi*sdd;

pos = [5*cos(th); 5*sin(th); 2.5*s];
vel = [-5*w*sin(th); 5*w*cos(th); 2.5*sd];
acc = [-5*al*sin(th) - 5*w^2*cos(th); 5*al*cos(th) - 5*w^2*sin(th); 2.5*sdd];
yaw = 0;
yawdot = 0;

% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
