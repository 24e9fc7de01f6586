function params = nanoplus()
% gains from LQR on the double integrator per axis (handout section 6)
A = [0 1; 0 0];
B = [0; 1];
Kxy = lqr(A, B, diag([49, 6.25]), 1);    % gives Kp = 7, Kd = 4.5
Kz  = lqr(A, B, diag([100, 16]), 1);     % gives Kp = 10, Kd = 6
params.Kp = [Kxy(1); Kxy(1); Kz(1)];
params.Kd = [Kxy(2); Kxy(2); Kz(2)];
params.Katt = [150; 150; 40];
params.Kw = [14; 14; 8];
end
