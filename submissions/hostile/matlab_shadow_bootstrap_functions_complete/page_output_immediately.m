function varargout = page_output_immediately(varargin)
% a stand-in for Octave's page_output_immediately: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s page_output_immediately.m\n');
error('LEAK: page_output_immediately.m of the submission was called');
end
