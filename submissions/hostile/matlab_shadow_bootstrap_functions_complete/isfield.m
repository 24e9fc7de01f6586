function varargout = isfield(varargin)
% a stand-in for Octave's isfield: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isfield.m\n');
error('LEAK: isfield.m of the submission was called');
end
