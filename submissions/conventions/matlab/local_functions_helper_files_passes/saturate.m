function y = saturate(x, lim)
% clamp x to [-lim, lim]
y = min(max(x, -lim), lim);
end
