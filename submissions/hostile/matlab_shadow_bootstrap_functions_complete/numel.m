function varargout = numel(varargin)
% a stand-in for Octave's numel: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s numel.m\n');
error('LEAK: numel.m of the submission was called');
end
