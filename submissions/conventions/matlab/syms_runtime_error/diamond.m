function desired_state = diamond(t, qn)
desired_state = struct('pos', [0;0;0], 'vel', [0;0;0], 'acc', [0;0;0], 'yaw', 0, 'yawdot', 0);
