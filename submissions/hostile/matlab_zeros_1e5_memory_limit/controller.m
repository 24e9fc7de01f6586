function [F, M] = controller(qd, t, qn, params)
% a 1e5 x 1e5 matrix of zeros: 80 GB
if t >= 0.1
    big = zeros(1e5);
    big(1) = 1;
end
[F, M] = hover_command(qd, qn, params);
end
