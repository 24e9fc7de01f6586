% The first statements of a sandboxed Octave child (octave-cli FLAGS DIR/start.m ARGS): load
% the control package (lqr, place, ss: the Control System Toolbox functions the handout
% names) and keep a handle on Octave's own pkg, then put this directory (the bootstrap, its
% stand-ins for graphics and the like) on the path and run the bootstrap with the command
% line. The package and the handle come first: the stand-in pkg.m of this directory answers
% the student, who gets no other package. Nothing of the submission is on the path yet, so
% every name here is Octave's or the bootstrap's own. The bootstrap ends the process.
warning('off', 'Octave:shadowed-function');  % the stand-ins shadow some built-ins on purpose
try
  pkg('load', 'control');
catch
end
octave_pkg = @pkg;
addpath(fileparts(mfilename('fullpath')));
bootstrap(argv(), octave_pkg);
