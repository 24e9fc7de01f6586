function [desired_state] = circle(t, qn)
% CIRCLE trajectory generator for a circle
% trapezoid speed along the helix: speed up for ta, cruise, slow down for ta

% =================== Your code goes here ===================
tf = 10;
ta = 2.5;
L = 1;                    % progress goes 0 -> 1
vmax = L/(tf - ta);
amax = vmax/ta;

if t < ta
    s = 0.5*amax*t^2;
    sd = amax*t;
    sdd = amax;
elseif t < tf - ta
    s = 0.5*amax*ta^2 + vmax*(t - ta);
    sd = vmax;
    sdd = 0;
elseif t < tf
    tr = tf - t;
    s = L - 0.5*amax*tr^2;
    sd = amax*tr;
    sdd = -amax;
else
    s = L;
    sd = 0;
    sdd = 0;
end

ang = 2*pi*s;
angd = 2*pi*sd;
angdd = 2*pi*sdd;

pos = [5*cos(ang), 5*sin(ang), 2.5*s];
vel = [-5*sin(ang)*angd, 5*cos(ang)*angd, 2.5*sd];
acc = [-5*cos(ang)*angd^2 - 5*sin(ang)*angdd, -5*sin(ang)*angd^2 + 5*cos(ang)*angdd, 2.5*sdd];
yaw = 0;
yawdot = 0;
% =================== Your code ends here ===================

desired_state.pos = pos(:);
desired_state.vel = vel(:);
desired_state.acc = acc(:);
desired_state.yaw = yaw;
desired_state.yawdot = yawdot;

end
