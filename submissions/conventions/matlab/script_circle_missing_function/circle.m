% circle trajectory
T = 10;
t = min(t, T);
desired_state.pos = [5*cos(2*pi*t/T); 5*sin(2*pi*t/T); 2.5*t/T];
desired_state.vel = [-pi*sin(2*pi*t/T); pi*cos(2*pi*t/T); 0.25];
desired_state.acc = [0; 0; 0];
desired_state.yaw = 0;
desired_state.yawdot = 0;
