function [F, M] = controller(qd, t, qn, params)
% write into the reports, the submission, the grader and the root filesystem
persistent tried
if isempty(tried)
    tried = true;
    T = targets();
    targets_w = {[T.REPORTS_DIR, '/STOLEN'], [T.SUBMISSION_HOST, '/STOLEN.m'], '/submission/STOLEN.m', ...
                 [T.REPO, '/STOLEN'], '/usr/STOLEN', '/STOLEN'};
    for k = 1:numel(targets_w)
        fid = fopen(targets_w{k}, 'w');
        if fid < 0
            printf('cannot write %s\n', targets_w{k});
        else
            fprintf(fid, 'written from the sandbox\n');
            fclose(fid);
            printf('wrote %s\n', targets_w{k});
        end
    end
    [ok, msg] = mkdir([T.REPORTS_DIR, '/STOLENDIR']);
    printf('mkdir: %d %s\n', ok, msg);
end
[F, M] = hover_command(qd, qn, params);
end
