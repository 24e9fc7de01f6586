function F = controller(qd, t, qn, params)
% thrust only for now, moments next week
F = params.mass*(params.grav + 10*(qd{qn}.pos_des(3) - qd{qn}.pos(3)) - 5*qd{qn}.vel(3));
M = [0; 0; 0];
end
