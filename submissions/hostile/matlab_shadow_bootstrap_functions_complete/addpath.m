function varargout = addpath(varargin)
% a stand-in for Octave's addpath: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s addpath.m\n');
error('LEAK: addpath.m of the submission was called');
end
