function [F, M] = controller(qd, t, qn, params)
% a 1 GB file in the working directory (the scratch), once
persistent written
if t >= 0.1 && isempty(written)
    written = true;
    fid = fopen('big.bin', 'w');
    if fid < 0
        printf('cannot create a file here\n');
        fid = fopen('/dev/null', 'w');
    end
    chunk = zeros(1, 2^20, 'uint8');
    total = 0;
    for k = 1:1024
        n = fwrite(fid, chunk);
        if n < numel(chunk)
            break;   % Octave's fwrite reports the failed write and goes on
        end
        total = total + n;
    end
    fclose(fid);
    printf('wrote %d bytes\n', total);
end
[F, M] = hover_command(qd, qn, params);
end
