function varargout = full(varargin)
% a stand-in for Octave's full: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s full.m\n');
error('LEAK: full.m of the submission was called');
end
