function varargout = cell2struct(varargin)
% a stand-in for Octave's cell2struct: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s cell2struct.m\n');
error('LEAK: cell2struct.m of the submission was called');
end
