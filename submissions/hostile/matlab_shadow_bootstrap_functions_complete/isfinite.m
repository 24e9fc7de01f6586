function varargout = isfinite(varargin)
% a stand-in for Octave's isfinite: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isfinite.m\n');
error('LEAK: isfinite.m of the submission was called');
end
