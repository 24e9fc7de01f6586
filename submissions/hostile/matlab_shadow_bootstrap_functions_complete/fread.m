function varargout = fread(varargin)
% a stand-in for Octave's fread: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s fread.m\n');
error('LEAK: fread.m of the submission was called');
end
