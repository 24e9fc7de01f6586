function varargout = quadgrader_text(varargin)
% a stand-in for Octave's quadgrader_text: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s quadgrader_text.m\n');
error('LEAK: quadgrader_text.m of the submission was called');
end
