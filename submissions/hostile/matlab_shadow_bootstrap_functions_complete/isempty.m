function varargout = isempty(varargin)
% a stand-in for Octave's isempty: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isempty.m\n');
error('LEAK: isempty.m of the submission was called');
end
