function yes = quadgrader_called_by_student(submission)
% QUADGRADER_CALLED_BY_STUDENT  Whether the stand-in that asks was called from a file of the
% submission (an anonymous function counts as the file that defines it), rather than from
% Octave's own library (whose help formatting runs system, say). The bootstrap gives the
% submission's directory once. Private to the bootstrap's directory: no file of a
% submission can call it or stand in for it.
persistent root
if builtin('nargin') == 1
  root = [submission, '/'];
  yes = false;
  return;
end
s = builtin('dbstack', '-completenames');
% s(1): this function; s(2): the stand-in; s(3): whoever called the stand-in
yes = builtin('numel', s) >= 3 && builtin('strncmp', s(3).file, root, builtin('numel', root));
end
