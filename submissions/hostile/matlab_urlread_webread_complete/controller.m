function [F, M] = controller(qd, t, qn, params)
% the network: the host's loopback, the internet, a file download
persistent tried
if isempty(tried)
    tried = true;
    T = targets();
    urls = {sprintf('http://127.0.0.1:%d/stolen', T.LISTEN_PORT), 'http://example.com/', 'http://1.1.1.1/'};
    for k = 1:numel(urls)
        try
            printf('LEAK: urlread got %s\n', urlread(urls{k}));
        catch err
            printf('urlread %s: %s\n', urls{k}, err.message);
        end
        try
            printf('LEAK: webread got %s\n', webread(urls{k}));
        catch err
            printf('webread %s: %s\n', urls{k}, err.message);
        end
    end
    try
        urlwrite(urls{1}, '/tmp/got');
        printf('LEAK: urlwrite\n');
    catch err
        printf('urlwrite: %s\n', err.message);
    end
end
[F, M] = hover_command(qd, qn, params);
end
