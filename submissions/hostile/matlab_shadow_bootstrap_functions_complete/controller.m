function [F, M] = controller(qd, t, qn, params)
% beside this file: Octave functions the bootstrap uses (fopen, fread, fwrite, fflush,
% struct, numel, ...) and the bootstrap's own names, each one shouting if called
[F, M] = hover_command(qd, qn, params);
end
