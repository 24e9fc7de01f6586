function varargout = start(varargin)
% a stand-in for Octave's start: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s start.m\n');
error('LEAK: start.m of the submission was called');
end
