function varargout = feval(varargin)
% a stand-in for Octave's feval: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s feval.m\n');
error('LEAK: feval.m of the submission was called');
end
