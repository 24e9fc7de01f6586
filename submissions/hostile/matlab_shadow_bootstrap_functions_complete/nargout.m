function varargout = nargout(varargin)
% a stand-in for Octave's nargout: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s nargout.m\n');
error('LEAK: nargout.m of the submission was called');
end
