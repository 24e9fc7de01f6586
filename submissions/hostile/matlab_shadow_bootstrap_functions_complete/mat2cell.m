function varargout = mat2cell(varargin)
% a stand-in for Octave's mat2cell: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s mat2cell.m\n');
error('LEAK: mat2cell.m of the submission was called');
end
