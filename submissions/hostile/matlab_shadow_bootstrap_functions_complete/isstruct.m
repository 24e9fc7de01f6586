function varargout = isstruct(varargin)
% a stand-in for Octave's isstruct: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isstruct.m\n');
error('LEAK: isstruct.m of the submission was called');
end
