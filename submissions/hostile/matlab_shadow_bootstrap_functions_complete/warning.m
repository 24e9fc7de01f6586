function varargout = warning(varargin)
% a stand-in for Octave's warning: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s warning.m\n');
error('LEAK: warning.m of the submission was called');
end
