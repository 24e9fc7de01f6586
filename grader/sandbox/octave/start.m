% The first statements of a sandboxed Octave child (octave-cli FLAGS DIR/start.m ARGS): load
% the control package (lqr, place, ss: the Control System Toolbox functions the handout
% names), then put this directory (the bootstrap, its stand-ins for graphics and the like)
% on the path and run the bootstrap with the command line. Nothing of the submission is on
% the path yet, so every name here is Octave's or the bootstrap's own. The bootstrap ends
% the process.
warning('off', 'Octave:shadowed-function');  % the stand-ins shadow some built-ins on purpose
try
  pkg('load', 'control');
catch
end
addpath(fileparts(mfilename('fullpath')));
bootstrap(argv());
