function desired_state = circle(t, qn)
% CIRCLE  The helix of the handout's circle task (section 7.1), the instructor's answer;
% a port of submissions/reference/circle.py.
%
% A helix about the vertical axis through (0, 0, 0), radius 5 m, from (5, 0, 0), one full
% counter-clockwise turn (seen from above) while z rises from 0 to 2.5 m, at rest at both
% ends: at rest at (5, 0, 2.5) from t = DURATION on, and for t = Inf.
%
% The progress along the helix speeds up smoothly over RAMP seconds, cruises, and slows
% down the same way (a quintic smoothstep in speed), so acceleration and jerk are
% continuous. Output: pos (m), vel (m/s), acc (m/s^2), 3x1 each; yaw, yawdot (0).

RADIUS = 5;     % m
HEIGHT = 2.5;   % m, the rise in z
DURATION = 9;   % s, from the start to rest at the end
RAMP = 2.5;     % s, to speed up and again to slow down

[s, sd, sdd] = progress(t, DURATION, RAMP);
k = 2 * pi;  % rad of angle per unit of progress (one turn)
th = k * s;
p = [RADIUS * cos(th); RADIUS * sin(th); HEIGHT * s];
dp = [-RADIUS * sin(th) * k; RADIUS * cos(th) * k; HEIGHT];       % d pos / ds
ddp = [-RADIUS * cos(th) * k^2; -RADIUS * sin(th) * k^2; 0];      % d2 pos / ds2

desired_state.pos = p;
desired_state.vel = dp * sd;
desired_state.acc = ddp * sd^2 + dp * sdd;
desired_state.yaw = 0;
desired_state.yawdot = 0;
end


function [s, sd, sdd] = progress(t, T, ramp)
% Progress s in [0, 1] at t (s), with ds/dt (1/s) and d2s/dt2 (1/s^2).
if t <= 0
  s = 0; sd = 0; sdd = 0;
  return;
end
if t >= T
  s = 1; sd = 0; sdd = 0;
  return;
end
rate = 1 / (T - ramp);  % cruise ds/dt
if t < ramp
  [s, sd, sdd] = speeding_up(t, rate, ramp);
elseif t <= T - ramp
  s = rate * (t - 0.5 * ramp); sd = rate; sdd = 0;
else
  [s, sd, sdd] = speeding_up(T - t, rate, ramp);
  s = 1 - s;
  sdd = -sdd;
end
end

