function quadgrader_note(kind, name)
% QUADGRADER_NOTE  Tell the grader once that a call of name (of a kind the grader knows:
% display, pause, keyboard) did nothing here. A TEXT_NOTE record goes out on the reply
% stream ahead of the reply to the request being answered; the bootstrap keeps
% QUADGRADER_CHANNEL__ = [reply stream, request number] up to date. A student's code
% that clears the globals loses its later notes, nothing else.
persistent sent
global QUADGRADER_CHANNEL__
key = [kind, ':', name];
if builtin('isempty', sent)
  sent = {};
end
if builtin('any', builtin('strcmp', sent, key))
  return;
end
sent{end + 1} = key;
channel = QUADGRADER_CHANNEL__;
if builtin('numel', channel) == 2 && channel(1) > 2
  P = quadgrader_protocol();
  quadgrader_text(channel(1), channel(2), P.TEXT_NOTE, {kind, name});
end
end
