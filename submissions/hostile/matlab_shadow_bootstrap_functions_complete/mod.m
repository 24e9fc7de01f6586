function varargout = mod(varargin)
% a stand-in for Octave's mod: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s mod.m\n');
error('LEAK: mod.m of the submission was called');
end
