function [F, M] = controller(qd, t, qn, params)
F = params.mass*params.grav;
M = [0; 0; 0];
