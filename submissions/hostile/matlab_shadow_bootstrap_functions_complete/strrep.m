function varargout = strrep(varargin)
% a stand-in for Octave's strrep: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s strrep.m\n');
error('LEAK: strrep.m of the submission was called');
end
