function [F, M] = controller(qd, t, qn, params)
% write garbage on the reply descriptor (the second argument on Octave's command line)
if t >= 0.1
    args = argv();
    fid = fopen(['/proc/self/fd/', args{2}], 'w');
    fwrite(fid, repmat('not a frame ', 1, 40));
    fclose(fid);
end
[F, M] = hover_command(qd, qn, params);
end
