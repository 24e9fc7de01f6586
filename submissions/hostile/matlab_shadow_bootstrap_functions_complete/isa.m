function varargout = isa(varargin)
% a stand-in for Octave's isa: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s isa.m\n');
error('LEAK: isa.m of the submission was called');
end
