function varargout = str2func(varargin)
% a stand-in for Octave's str2func: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s str2func.m\n');
error('LEAK: str2func.m of the submission was called');
end
