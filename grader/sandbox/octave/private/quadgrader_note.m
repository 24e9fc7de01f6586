function quadgrader_note(kind, name)
% QUADGRADER_NOTE  Tell the grader once that a call of name (of a kind the grader knows:
% display, pause, keyboard) did nothing here. A TEXT_NOTE record goes out on the reply
% stream ahead of the reply to the request being answered; the bootstrap keeps the
% globals QUADGRADER_REPLY__ (the reply stream) and QUADGRADER_SEQ__ (the request's
% number) up to date. A student's code that clears the globals loses its later notes,
% nothing else.
persistent sent
global QUADGRADER_REPLY__ QUADGRADER_SEQ__
key = [kind, ':', name];
if builtin('isempty', sent)
  sent = {};
end
if builtin('any', builtin('strcmp', sent, key))
  return;
end
sent{end + 1} = key;
w = QUADGRADER_REPLY__;
seq = QUADGRADER_SEQ__;
if builtin('numel', w) == 1 && w > 2 && builtin('numel', seq) == 1
  P = quadgrader_protocol();
  quadgrader_text(w, seq, P.TEXT_NOTE, {kind, name});
end
end
