function [s, sd, sdd] = speeding_up(tau, rate, span)
% SPEEDING_UP  Progress s (0 to rate*span/2) tau seconds into a speed-up of span seconds,
% with ds/dt (1/s) and d2s/dt2 (1/s^2): the speed follows a quintic smoothstep from 0 to
% rate, so acceleration and jerk are continuous. A helper file of the answer key, used
% by circle.m and diamond.m.
x = tau / span;
s = rate * span * x^4 * (2.5 - 3 * x + x * x);
sd = rate * x^3 * (10 - 15 * x + 6 * x * x);
sdd = rate / span * 30 * x * x * (1 - x)^2;
end
