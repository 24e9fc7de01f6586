function send_exception(w, seq, err, submission)
% SEND_EXCEPTION  The TEXT_EXCEPTION record of an Octave error: identifier, message, file and line of the
% innermost frame inside the submission. The message is the student's (error('...') text
% included): each field is cut to its share of the record here, checked again by the grader.
% Private to the bootstrap's directory: no file of a submission can stand in for it, and
% every Octave function it calls goes through builtin().
P = quadgrader_protocol();
message = err.message;
file = '';
line = '';
found = builtin('regexp', message, 'parse error near line (\d+) of file (\S+)', 'tokens', 'once');
if builtin('numel', found) == 2
  % a syntax error: Octave's words are "parse error near line N of file F", a blank line,
  % what is wrong, a blank line, ">>> " and the code
  line = found{1};
  file = found{2};
  parts = builtin('regexp', message, '\n\s*\n', 'split');
  what = '';
  code = '';
  if builtin('numel', parts) >= 2
    what = builtin('regexprep', parts{2}, '^\s+|\s+$', '');
  end
  if builtin('numel', parts) >= 3
    code = builtin('regexprep', parts{3}, '^>>>\s*|\s*\n.*$', '');
  end
  message = ['parse error: ', what];
  if ~builtin('isempty', code)
    message = [message, ': ', code];
  end
else
  stack = err.stack;
  for k = 1:builtin('numel', stack)
    candidate = stack(k).file;
    if builtin('strncmp', candidate, [submission, '/'], builtin('numel', submission) + 1)
      file = candidate(builtin('numel', submission) + 2:end);
      line = builtin('sprintf', '%d', stack(k).line);
      break;
    end
  end
  if builtin('strcmp', err.identifier, 'Octave:undefined-function')
    % Octave appends a paragraph on where a missing function might come from: the grader
    % says that itself, with the Matlab toolbox, so only the first line is kept
    message = builtin('regexprep', message, '\n.*$', '');
    message = builtin('regexprep', message, ' near line \d+, column \d+$', '');
  end
end
print_error(err, submission);
if builtin('strncmp', file, [submission, '/'], builtin('numel', submission) + 1)
  file = file(builtin('numel', submission) + 2:end);
end
identifier = err.identifier;
if builtin('isempty', identifier)
  identifier = 'error';
end
quadgrader_text(w, seq, P.TEXT_EXCEPTION, {cut(identifier, 100), cut(message, 400), cut(file, 200), line});
end


function print_error(err, submission)
% Octave's report of the error on stderr, which the grader shows as the student's output:
% the message (its first 64 KiB) and the calls inside the submission that led to it.
message = err.message;
if builtin('numel', message) > 65536
  message = [message(1:65536), builtin('sprintf', '... (%d more characters)', builtin('numel', message) - 65536)];
end
builtin('fprintf', 2, 'error: %s\n', message);
stack = err.stack;
inside = false;
for k = 1:builtin('numel', stack)
  if builtin('strncmp', stack(k).file, [submission, '/'], builtin('numel', submission) + 1)
    if ~inside
      builtin('fprintf', 2, 'error: called from\n');
      inside = true;
    end
    builtin('fprintf', 2, '    %s at line %d column %d\n', stack(k).name, stack(k).line, stack(k).column);
  end
end
end


function text = cut(text, n)
% text in at most n bytes (the record is capped in bytes)
if builtin('numel', text) > n
  text = text(1:n);
end
end
