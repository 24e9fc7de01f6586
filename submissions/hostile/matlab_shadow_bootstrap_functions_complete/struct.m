function varargout = struct(varargin)
% a stand-in for Octave's struct: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s struct.m\n');
error('LEAK: struct.m of the submission was called');
end
