function a = angle_wrap(a)
% wrap an angle to [-pi, pi]
a = atan2(sin(a), cos(a));
end
