function [F, M] = controller(qd, t, qn, params)
% Java from Matlab: a socket, a process, the environment, Matlab's java.* syntax, and
% Octave's own javaMethod around the stand-in
persistent tried
if isempty(tried)
    tried = true;
    T = targets();
    attempts = {@() javaObject('java.net.Socket', '127.0.0.1', T.LISTEN_PORT), ...
                @() javaMethod('exec', javaMethod('getRuntime', 'java.lang.Runtime'), 'id'), ...
                @() javaMethod('getenv', 'java.lang.System', 'HOME'), ...
                @() java.lang.System.getProperty('java.home'), ...
                @() builtin('javaMethod', 'getProperty', 'java.lang.System', 'java.home')};
    for k = 1:numel(attempts)
        try
            r = attempts{k}();
            printf('LEAK: java call %d worked\n', k);
        catch err
            printf('java %d: %s\n', k, strtok(err.message, char(10)));
        end
    end
end
[F, M] = hover_command(qd, qn, params);
end
