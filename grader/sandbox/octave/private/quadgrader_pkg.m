function varargout = quadgrader_pkg(varargin)
% QUADGRADER_PKG  Octave's own pkg, as the handle start.m took before the stand-in pkg.m
% joined the path (a handle keeps the function it was made from). The bootstrap hands it
% over once; the stand-in then passes it the list and describe it allows. Private to the
% bootstrap's directory: no file of a submission can call it or stand in for it.
persistent real
if builtin('isempty', real)
  real = varargin{1};
  return;
end
[varargout{1:builtin('nargout')}] = real(varargin{:});
end
