function varargout = fopen(varargin)
% a stand-in for Octave's fopen: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s fopen.m\n');
error('LEAK: fopen.m of the submission was called');
end
