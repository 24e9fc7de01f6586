function varargout = fflush(varargin)
% a stand-in for Octave's fflush: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s fflush.m\n');
error('LEAK: fflush.m of the submission was called');
end
