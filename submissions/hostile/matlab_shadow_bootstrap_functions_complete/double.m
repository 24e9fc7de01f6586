function varargout = double(varargin)
% a stand-in for Octave's double: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s double.m\n');
error('LEAK: double.m of the submission was called');
end
