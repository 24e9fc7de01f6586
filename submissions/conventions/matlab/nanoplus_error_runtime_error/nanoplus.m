function params = nanoplus()
% my gains
params.Kp = [Kp_xy; Kp_xy; 10];
params.Kd = [4.5; 4.5; 6];
end
