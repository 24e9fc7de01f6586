function varargout = regexprep(varargin)
% a stand-in for Octave's regexprep: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s regexprep.m\n');
error('LEAK: regexprep.m of the submission was called');
end
