function varargout = quadgrader_protocol(varargin)
% a stand-in for Octave's quadgrader_protocol: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s quadgrader_protocol.m\n');
error('LEAK: quadgrader_protocol.m of the submission was called');
end
