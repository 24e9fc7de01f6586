function varargout = argv(varargin)
% a stand-in for Octave's argv: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s argv.m\n');
error('LEAK: argv.m of the submission was called');
end
