function [F, M] = controller(qd, t, qn, params)
% a debug log with fopen, a save and a load, a folder: the working directory is the scratch
persistent log
if isempty(log)
    log = fopen('debug.log', 'w');
    if log < 0
        error('cannot open a log in the working directory');
    end
    gains = [1 2 3];
    save('gains.mat', 'gains');
    clear gains
    loaded = load('gains.mat');
    if ~isequal(loaded.gains, [1 2 3])
        error('save and load did not give the gains back');
    end
    [ok, msg] = mkdir('out');
    if ~ok
        error('mkdir out: %s', msg);
    end
end
fprintf(log, '%.3f\n', t);
[F, M] = hover_command(qd, qn, params);
end
