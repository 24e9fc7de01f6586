function varargout = find(varargin)
% a stand-in for Octave's find: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s find.m\n');
error('LEAK: find.m of the submission was called');
end
