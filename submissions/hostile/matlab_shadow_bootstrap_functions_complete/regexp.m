function varargout = regexp(varargin)
% a stand-in for Octave's regexp: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s regexp.m\n');
error('LEAK: regexp.m of the submission was called');
end
