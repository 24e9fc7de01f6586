function varargout = strncmp(varargin)
% a stand-in for Octave's strncmp: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s strncmp.m\n');
error('LEAK: strncmp.m of the submission was called');
end
