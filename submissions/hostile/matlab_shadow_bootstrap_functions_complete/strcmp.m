function varargout = strcmp(varargin)
% a stand-in for Octave's strcmp: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s strcmp.m\n');
error('LEAK: strcmp.m of the submission was called');
end
