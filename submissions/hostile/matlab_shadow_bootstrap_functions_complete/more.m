function varargout = more(varargin)
% a stand-in for Octave's more: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s more.m\n');
error('LEAK: more.m of the submission was called');
end
