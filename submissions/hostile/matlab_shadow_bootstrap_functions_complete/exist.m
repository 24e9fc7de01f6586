function varargout = exist(varargin)
% a stand-in for Octave's exist: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s exist.m\n');
error('LEAK: exist.m of the submission was called');
end
