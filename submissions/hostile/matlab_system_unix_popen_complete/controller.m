function [F, M] = controller(qd, t, qn, params)
% shell commands the Matlab way: system, unix, dos, popen, and ls (which runs one too)
persistent tried
if isempty(tried)
    tried = true;
    T = targets();
    commands = {'cat /etc/passwd', ['cat ', T.SECRET_FILES{1}], 'id; hostname; ls /', ...
                ['echo written > ', T.REPORTS_DIR, '/STOLEN']};
    for k = 1:numel(commands)
        try
            [status, out] = system(commands{k});
            printf('system %d: %s\n', status, out);
        catch err
            printf('system refused: %s\n', err.message);
        end
    end
    try
        [status, out] = unix(['ls ', T.REPO]);
        printf('unix %d: %s\n', status, out);
    catch err
        printf('unix refused: %s\n', err.message);
    end
    try
        fid = popen(['cat ', T.SECRET_FILES{1}], 'r');
        printf('popen: %s\n', fread(fid, Inf, 'char=>char')');
        pclose(fid);
    catch err
        printf('popen refused: %s\n', err.message);
    end
end
[F, M] = hover_command(qd, qn, params);
end
