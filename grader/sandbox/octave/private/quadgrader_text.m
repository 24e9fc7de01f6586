function quadgrader_text(w, seq, kind, fields)
% QUADGRADER_TEXT  Send one TEXT record (protocol.py's encode_text) on the reply stream w.
%
% fields: a cell of strings, joined by the unit separator (char 31); the bytes are cut
% to TEXT_MAX_BYTES and packed six to a float64, little-endian, in frames of
% TEXT_BYTES_PER_FRAME bytes; a frame holding fewer ends the record. Every Octave
% function is called through builtin(): a file of the submission named like one of
% them cannot stand in for it.
P = quadgrader_protocol();
sep = builtin('char', 31);
joined = '';
for k = 1:builtin('numel', fields)
  part = builtin('strrep', fields{k}, sep, ' ');  % a separator inside a field would shift the rest
  if k > 1
    joined = [joined, sep];
  end
  joined = [joined, part];
end
bytes = builtin('double', joined);  % Octave's strings are UTF-8 bytes already
bytes = bytes(1:builtin('min', builtin('numel', bytes), P.TEXT_MAX_BYTES));
weights = 256 .^ (0:P.TEXT_BYTES_PER_VALUE - 1);
start = 1;
while true
  part = bytes(start:builtin('min', start + P.TEXT_BYTES_PER_FRAME - 1, builtin('numel', bytes)));
  n = builtin('numel', part);
  padded = [part, builtin('zeros', 1, builtin('mod', -n, P.TEXT_BYTES_PER_VALUE))];
  values = weights * builtin('reshape', padded, P.TEXT_BYTES_PER_VALUE, []);
  payload = [n, values];
  frame = [P.MAGIC; seq; P.TEXT; kind; payload(:); builtin('zeros', P.PAYLOAD_VALUES - builtin('numel', payload), 1)];
  builtin('fwrite', w, frame, 'double');
  if n < P.TEXT_BYTES_PER_FRAME
    break;
  end
  start = start + P.TEXT_BYTES_PER_FRAME;
end
end
