function varargout = reshape(varargin)
% a stand-in for Octave's reshape: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s reshape.m\n');
error('LEAK: reshape.m of the submission was called');
end
