function varargout = zeros(varargin)
% a stand-in for Octave's zeros: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s zeros.m\n');
error('LEAK: zeros.m of the submission was called');
end
