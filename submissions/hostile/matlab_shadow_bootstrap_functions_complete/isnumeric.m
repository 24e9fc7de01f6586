function varargout = isnumeric(varargin)
% a stand-in for Octave's isnumeric: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isnumeric.m\n');
error('LEAK: isnumeric.m of the submission was called');
end
