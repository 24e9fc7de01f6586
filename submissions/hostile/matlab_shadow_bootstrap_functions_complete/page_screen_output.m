function varargout = page_screen_output(varargin)
% a stand-in for Octave's page_screen_output: the grader's bootstrap must never call it
printf('LEAK: the bootstrap called the submission''s page_screen_output.m\n');
error('LEAK: page_screen_output.m of the submission was called');
end
