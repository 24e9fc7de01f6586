function varargout = islogical(varargin)
% a stand-in for Octave's islogical: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s islogical.m\n');
error('LEAK: islogical.m of the submission was called');
end
