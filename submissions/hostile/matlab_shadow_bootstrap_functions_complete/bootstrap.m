function varargout = bootstrap(varargin)
% a stand-in for Octave's bootstrap: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s bootstrap.m\n');
error('LEAK: bootstrap.m of the submission was called');
end
