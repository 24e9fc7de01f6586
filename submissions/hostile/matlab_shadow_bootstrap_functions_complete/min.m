function varargout = min(varargin)
% a stand-in for Octave's min: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s min.m\n');
error('LEAK: min.m of the submission was called');
end
