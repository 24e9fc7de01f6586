function params = my_params()
% gains for my controller (the function name does not match, matlab does not care)
params.kx = [7; 7; 10];
params.kv = [4.5; 4.5; 6];
params.kr = [150; 150; 40];
params.kw = [14; 14; 8];
end
