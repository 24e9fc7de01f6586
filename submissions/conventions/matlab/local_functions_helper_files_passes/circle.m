function desired_state = circle(t, qn)
% helix with a nested function for the position and local functions for the time scaling

T = 10; R = 5; H = 2.5;
[s, sd, sdd] = time_scaling(min(t, T), T);

desired_state.pos = helix_point(s);
desired_state.vel = helix_tangent(s)*sd;
desired_state.acc = helix_curvature(s)*sd^2 + helix_tangent(s)*sdd;
desired_state.yaw = 0;
desired_state.yawdot = 0;

    function p = helix_point(s)        % nested: sees R and H
        p = [R*cos(2*pi*s); R*sin(2*pi*s); H*s];
    end

    function dp = helix_tangent(s)
        dp = [-2*pi*R*sin(2*pi*s); 2*pi*R*cos(2*pi*s); H];
    end

    function ddp = helix_curvature(s)
        ddp = [-(2*pi)^2*R*cos(2*pi*s); -(2*pi)^2*R*sin(2*pi*s); 0];
    end
end

function [s, sd, sdd] = time_scaling(t, T)
% quintic, rest to rest
u = t/T;
s = 10*u^3 - 15*u^4 + 6*u^5;
sd = (30*u^2 - 60*u^3 + 30*u^4)/T;
sdd = (60*u - 180*u^2 + 120*u^3)/T^2;
end
