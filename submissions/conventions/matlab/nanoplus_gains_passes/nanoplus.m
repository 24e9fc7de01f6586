function params = nanoplus()
% NANOPLUS basic parameters for nanoplus quadrotor
%   nanoplus outputs the basic parameters (mass, gravity and inertia) of
%   the quadrotor

m = 0.176; % weight (in kg) with 5 vicon markers (each is about 0.25g)
g = 9.81; % gravitational constant
I = [2.5e-4, 0, 2.55e-6;
     0, 2.32e-4, 0;
     2.55e-6, 0, 3.738e-4];% inertial tensor in m^2 kg
L = 0.086; % arm length in m

params.mass = m;
params.I    = I;
params.invI = inv(I);
params.grav = g;
params.arm_length = L;

params.maxangle = 40*pi/180; % you can specify the maximum commanded angle here
params.maxF     = 2.5*m*g;   % left these untouched from the nano plus
params.minF     = 0.05*m*g;  % left these untouched from the nano plus

% You can add any fields you want in params
% for example you can add your controller gains by
% params.k = 0, and they will be passed into controller.m
params.Kp = [7; 7; 10];
params.Kd = [4.5; 4.5; 6];
params.Kp_att = [150; 150; 40];
params.Kd_att = [14; 14; 8];

end
