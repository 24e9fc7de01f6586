function varargout = sprintf(varargin)
% a stand-in for Octave's sprintf: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s sprintf.m\n');
error('LEAK: sprintf.m of the submission was called');
end
