function varargout = pkg(varargin)
% a stand-in for Octave's pkg: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s pkg.m\n');
error('LEAK: pkg.m of the submission was called');
end
