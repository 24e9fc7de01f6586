function params = drone250x()
% DRONE250X parameters of the 250x quadrotor, and my controller gains

m = 0.5;          % kg
g = 9.81;
I = [2.5e-4  0       2.55e-6;
     0       2.32e-4 0;
     2.55e-6 0       3.738e-4];

params.mass = m;
params.I    = I;
params.invI = inv(I);
params.grav = g;
params.arm_length = 0.125;

params.maxangle = 40*pi/180;
params.maxF = 4.0*m*g;
params.minF = 0.05*m*g;

% gains, read by controller.m
%          kpx kpy kpz  kdx kdy kdz
params.k = [6   6   8.5  4   4   5.2];
%                phi  theta psi   p   q   r
params.k_angle = [190  190   60    19  19  10];

end
