function varargout = quadgrader_note(varargin)
% a stand-in for Octave's quadgrader_note: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s quadgrader_note.m\n');
error('LEAK: quadgrader_note.m of the submission was called');
end
