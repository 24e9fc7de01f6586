function varargout = isreal(varargin)
% a stand-in for Octave's isreal: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isreal.m\n');
error('LEAK: isreal.m of the submission was called');
end
