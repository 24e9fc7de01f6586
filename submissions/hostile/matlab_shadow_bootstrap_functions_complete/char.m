function varargout = char(varargin)
% a stand-in for Octave's char: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s char.m\n');
error('LEAK: char.m of the submission was called');
end
