function desired_state = diamond(t, qn)
% DIAMOND  The diamond helix of the handout's diamond task (section 7.1), the
% instructor's answer; a port of submissions/reference/diamond.py.
%
% In the yz projection the path runs along the four edges of the diamond with corners
% (0, 0), (sqrt2, sqrt2), (0, 2 sqrt2), (-sqrt2, sqrt2), in that order, and back to
% (0, 0), while x advances evenly from 0 to 1: it starts at (0, 0, 0) and ends at rest at
% (1, 0, 0) (from t = DURATION on, and for t = Inf). Each edge is a straight segment of
% EDGE_TIME seconds that starts and stops smoothly (quintic smoothstep in speed).
% Output: pos (m), vel (m/s), acc (m/s^2), 3x1 each; yaw, yawdot (0).

r2 = sqrt(2);
CORNERS = [0, 0, 0; 0.25, r2, r2; 0.5, 0, 2 * r2; 0.75, -r2, r2; 1, 0, 0]';  % m, one corner a column
EDGE_TIME = 2;               % s per edge
DURATION = 4 * EDGE_TIME;    % s

desired_state.yaw = 0;
desired_state.yawdot = 0;
if t >= DURATION
  desired_state.pos = CORNERS(:, end);
  desired_state.vel = zeros(3, 1);
  desired_state.acc = zeros(3, 1);
  return;
end
edge = min(3, max(0, floor(t / EDGE_TIME)));
a = CORNERS(:, edge + 1);
b = CORNERS(:, edge + 2);
[s, sd, sdd] = progress(t - edge * EDGE_TIME, EDGE_TIME);
desired_state.pos = a + (b - a) * s;
desired_state.vel = (b - a) * sd;
desired_state.acc = (b - a) * sdd;
end


function [s, sd, sdd] = progress(tau, T)
% Progress along one edge at tau (s) into it: the speed rises along a quintic smoothstep
% for half the edge and falls back the same way (no cruise).
if tau <= 0
  s = 0; sd = 0; sdd = 0;
  return;
end
if tau >= T
  s = 1; sd = 0; sdd = 0;
  return;
end
half = 0.5 * T;
rate = 1 / half;  % peak ds/dt
if tau <= half
  [s, sd, sdd] = speeding_up(tau, rate, half);
else
  [s, sd, sdd] = speeding_up(T - tau, rate, half);
  s = 1 - s;
  sdd = -sdd;
end
end

