function [s, sd] = cubic_step(t, T)
% cubic from 0 to 1 in T seconds, zero speed at both ends
if t <= 0
    s = 0; sd = 0;
elseif t >= T
    s = 1; sd = 0;
else
    s = 3*(t/T)^2 - 2*(t/T)^3;
    sd = 6*t/T^2 - 6*t^2/T^3;
end
end
