function varargout = fwrite(varargin)
% a stand-in for Octave's fwrite: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s fwrite.m\n');
error('LEAK: fwrite.m of the submission was called');
end
