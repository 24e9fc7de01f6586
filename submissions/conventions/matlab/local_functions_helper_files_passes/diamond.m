function desired_state = diamond(t, qn)
% diamond: piecewise quintic between the corners, via a local function
c = corners();
if t >= 8
    desired_state = rest_at(c(:,end));
    return;
end
k = floor(t/2) + 1;
[s, sd, sdd] = smooth01((t - 2*(k-1))/2);
d = c(:,k+1) - c(:,k);
desired_state = struct('pos', c(:,k) + d*s, 'vel', d*sd/2, 'acc', d*sdd/4, 'yaw', 0, 'yawdot', 0);
end

function c = corners()
r = sqrt(2);
c = [0 0 0; 0.25 r r; 0.5 0 2*r; 0.75 -r r; 1 0 0]';
end

function ds = rest_at(p)
ds = struct('pos', p, 'vel', [0;0;0], 'acc', [0;0;0], 'yaw', 0, 'yawdot', 0);
end

function [s, sd, sdd] = smooth01(u)
s = 10*u^3 - 15*u^4 + 6*u^5;
sd = 30*u^2 - 60*u^3 + 30*u^4;
sdd = 60*u - 180*u^2 + 120*u^3;
end
