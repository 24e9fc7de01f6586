function desired_state = circle(t, qn)
% constant angular speed; I freeze the motion after T by multiplying with (t < T)
T = 12; w = 2*pi/T;
tc = min(t, T);
moving = (t < T);
desired_state.pos = [5*cos(w*tc); 5*sin(w*tc); 2.5*tc/T];
desired_state.vel = [-5*w*sin(w*t); 5*w*cos(w*t); 2.5/T]*moving;
desired_state.acc = [-5*w^2*cos(w*t); -5*w^2*sin(w*t); 0]*moving;
desired_state.yaw = 0;
desired_state.yawdot = 0;
end
