function bootstrap(args)
% BOOTSTRAP  The trusted entry of a sandboxed Octave child: calls the student's Matlab
% functions and answers the grader's frames (grader/sandbox/protocol.py).
%
%   octave-cli FLAGS DIR/start.m READ_FD WRITE_FD SUBMISSION CONTROLLER TRAJECTORY|- NANOPLUS|-
%
% CONTROLLER, TRAJECTORY and NANOPLUS are FILE:FUNCTION as the grader found them
% (grader/grade/layout.py). A function is called by its file's name, as Matlab calls
% it, whatever name its first line gives it.
%
% The frames travel over the two pipe descriptors, opened as /proc/self/fd/N: one
% fread of one frame per request (a pipe read returns what is there, never waiting
% for more than was asked), one fwrite and an fflush per reply. stdin is /dev/null;
% stdout and stderr are the student's prints, which the grader captures.
%
% The course's structures, built per call:
%   qd{1}: pos, vel, euler = [roll; pitch; yaw] (Z-X-Y), omega, pos_des, vel_des, acc_des
%          (3x1 columns), yaw_des, yawdot_des; qn = 1
%   params: mass, grav (= gravity), I, invI, arm_length, maxangle, maxF, minF, and the
%          grader's kF, kM, km, gamma, rotor_speed_min, rotor_speed_max; plus the extra
%          fields of the student's nanoplus.m (its physical fields keep the grader's
%          values: each one it set differently goes to the grader as a TEXT_PARAM record)
%   [F, M] = controller(qd, t, qn, params): F 1 number, M 3 (any orientation)
%   desired_state = circle(t, qn): a struct with pos, vel, acc (3 each), yaw, yawdot
%
% Everything the student's code does becomes a numeric ERROR frame, after a TEXT record
% with Octave's message and the innermost file and line inside the submission; the
% grader writes the sentence. The submission comes first on the path (like Matlab's
% current folder), so from the moment it joins, every Octave function this file uses is
% called through builtin(): a student's fwrite.m or struct.m changes what the student's
% code calls, never what the bootstrap calls (the grader refuses a submission holding a
% builtin.m). The helpers it shares with the stubs are in private/, which only files of
% this directory can call and no file elsewhere can replace.

% ---- before any student code: Octave's own settings, the pipes, the packages ----------
P = quadgrader_protocol();
submission = args{3};
names = {spec_name(args{4}), spec_name(args{5}), spec_name(args{6})};
more off;
page_screen_output(false);
page_output_immediately(true);  % what the student printed before a failure is not lost with the child
crash_dumps_octave_core(false);  % no octave-workspace file when a limit kills the child
sighup_dumps_octave_core(false);
sigterm_dumps_octave_core(false);
r = fopen(['/proc/self/fd/', args{1}], 'r', 'ieee-le');
w = fopen(['/proc/self/fd/', args{2}], 'w', 'ieee-le');
global QUADGRADER_CHANNEL__
QUADGRADER_CHANNEL__ = [w, 0];
try
  pkg('load', 'control');  % lqr, place, ss: the Control System Toolbox functions the handout names
catch
end
try
  addpath(submission);
catch err
  send_exception(w, 0, err, submission);
  send_frame(w, 0, P.ERROR, P.ERR_IMPORT, error_payload(P.MODULE_CONTROLLER));
  finish(1);
end
% ---- from here on every call of an Octave function goes through builtin() ----------

% "import": each function must exist and parse (nargout parses the file, so a syntax
% error is found now, and the first call costs no parsing)
outputs = [2, 1, 1];
modules = [P.MODULE_CONTROLLER, P.MODULE_TRAJECTORY, P.MODULE_NANOPLUS];
for k = 1:3
  if builtin('isempty', names{k})
    continue;
  end
  if builtin('exist', names{k}) ~= 2
    send_frame(w, 0, P.ERROR, P.ERR_MISSING_FUNCTION, error_payload(modules(k)));
    finish(0);
  end
  try
    outputs(k) = builtin('nargout', names{k});
  catch err
    send_exception(w, 0, err, submission);
    send_frame(w, 0, P.ERROR, error_code(err, P.ERR_IMPORT), error_payload(modules(k)));
    finish(0);
  end
end

v = builtin('fread', r, 36, 'double');
if builtin('numel', v) < 36
  finish(0);
end
if v(1) ~= P.MAGIC || v(3) ~= P.PARAMS
  send_frame(w, 0, P.ERROR, P.ERR_BAD_REQUEST, []);
  finish(1);
end
params = make_params(v(5:end));
if ~builtin('isempty', names{3})
  [params, failure] = merge_nanoplus(w, params, names{3}, outputs(3), submission, P);
  if ~builtin('isempty', failure)
    send_frame(w, 0, P.ERROR, failure(1), failure(2:end));
    finish(0);
  end
end
send_frame(w, 0, P.READY, 0, []);

% ---- the loop: one frame in, one frame out ---------------------------------------------
% Octave pays for every expression it evaluates, so the common case takes as few as it can:
% the struct comes from one slice of the frame, the reply is one preallocated vector, and
% a well-formed return is checked in one condition (anything else is checked field by field).
MAGIC = P.MAGIC;
TICK = P.TICK;
SAMPLE = P.SAMPLE;
controller = builtin('str2func', names{1});  % a handle: the student's function by its file's name
if ~builtin('isempty', names{2})
  trajectory = builtin('str2func', names{2});
end
QD_FIELDS = {'pos'; 'vel'; 'quat'; 'omega'; 'euler'; 'pos_des'; 'vel_des'; 'acc_des'; 'yaw_des'; 'yawdot_des'};
QD_SIZES = [3; 3; 4; 3; 3; 3; 3; 3; 1; 1];  % frame values 7:33 in this order (protocol.py's TICK)
reply = [MAGIC; 0; P.REPLY; 0; builtin('zeros', P.PAYLOAD_VALUES, 1)];
seq = 0;
while true
  v = builtin('fread', r, 36, 'double');
  if builtin('numel', v) < 36 || v(1) ~= MAGIC
    if builtin('numel', v) > 0
      send_frame(w, seq + 1, P.ERROR, P.ERR_BAD_REQUEST, []);
      finish(1);
    end
    break;  % the grader closed its end
  end
  seq = v(2);
  QUADGRADER_CHANNEL__ = [w, seq];
  if v(3) == TICK
    if v(6)
      qd = {builtin('cell2struct', builtin('mat2cell', v(7:33), QD_SIZES, 1), QD_FIELDS, 1)};
    else
      [d, failure] = student_desired(trajectory, v(5), outputs(2), w, seq, submission, P);
      if ~builtin('isempty', failure)
        send_frame(w, seq, P.ERROR, failure(1), failure(2:end));
        continue;
      end
      qd = {builtin('cell2struct', builtin('mat2cell', [v(7:22); d], QD_SIZES, 1), QD_FIELDS, 1)};
      reply(9:19) = d;
    end
    try
      [F, M] = controller(qd, v(5), 1, params);
    catch err
      send_exception(w, seq, err, submission);
      if outputs(1) >= 0 && outputs(1) < 2  % it declares fewer outputs than [F, M]
        send_frame(w, seq, P.ERROR, P.ERR_INVALID_OUTPUT, error_payload(P.MODULE_CONTROLLER, 0, P.P_NOT_TUPLE, outputs(1)));
      else
        send_frame(w, seq, P.ERROR, error_code(err, P.ERR_EXCEPTION), error_payload(P.MODULE_CONTROLLER));
      end
      continue;
    end
    try
      c = [F; M(:)];
      if builtin('numel', F) == 1 && builtin('isa', c, 'double') && builtin('isreal', c) && c.' * c < Inf
        reply(2) = seq;
        reply(5:8) = c;  % exactly four numbers, or an error: checked below
        builtin('fwrite', w, reply, 'double');
        builtin('fflush', w);
        continue;
      end
    catch
    end
    [c, failure] = checked_command(F, M, P);
    if ~builtin('isempty', failure)
      send_frame(w, seq, P.ERROR, failure(1), failure(2:end));
      continue;
    end
    reply(2) = seq;
    reply(5:8) = c;
    builtin('fwrite', w, reply, 'double');
    builtin('fflush', w);
  elseif v(3) == SAMPLE
    [d, failure] = student_desired(trajectory, v(5), outputs(2), w, seq, submission, P);
    if ~builtin('isempty', failure)
      send_frame(w, seq, P.ERROR, failure(1), failure(2:end));
      continue;
    end
    send_frame(w, seq, P.REPLY, 0, d);
  elseif v(3) == P.BYE
    break;
  else
    send_frame(w, seq, P.ERROR, P.ERR_BAD_REQUEST, []);
  end
end
finish(0);
end


function name = spec_name(spec)
% The function to call from FILE:FUNCTION (Matlab calls it by its file's name); '' for '-'.
if builtin('strcmp', spec, '-')
  name = '';
else
  name = builtin('regexprep', spec, ':.*$', '');
end
end


function finish(code)
% End the process: what the student printed is flushed first. 'force': no finish.m of theirs.
% The stand-ins tell the grader nothing more (Octave's own exit calls close, say).
global QUADGRADER_CHANNEL__
QUADGRADER_CHANNEL__ = [];
builtin('fflush', 1);
builtin('fflush', 2);
builtin('exit', code, 'force');
end


function send_frame(w, seq, kind, code, payload)
P = quadgrader_protocol();
payload = builtin('double', payload(:));
frame = [P.MAGIC; seq; kind; code; payload; builtin('zeros', P.PAYLOAD_VALUES - builtin('numel', payload), 1)];
if kind == P.ERROR
  builtin('fflush', 1);  % the student's prints reach the grader before the error that follows them
  builtin('fflush', 2);
end
builtin('fwrite', w, frame, 'double');
builtin('fflush', w);
end


function payload = error_payload(module, varargin)
% The ERROR payload: field, problem, value (each 0 unless given, in that order),
% exception class (-1: Octave's, not one of Python's), line (-1), module.
given = [varargin{:}, 0, 0, 0];
payload = [given(1:3), -1, -1, module];
end


function code = error_code(err, usual)
% ERR_MEMORY for Octave's out-of-memory error (the address-space limit), else usual.
P = quadgrader_protocol();
code = usual;
if builtin('strcmp', err.identifier, 'Octave:bad-alloc') || ~builtin('isempty', builtin('strfind', err.message, 'out of memory'))
  code = P.ERR_MEMORY;
end
end


function send_exception(w, seq, err, submission)
% The TEXT_EXCEPTION record of an Octave error: identifier, message, file and line of the
% innermost frame inside the submission. The message is the student's (error('...') text
% included): each field is cut to its share of the record here, checked again by the grader.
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


function params = make_params(p)
% params from the PARAMS payload (protocol.PARAM_LAYOUT order): the course's names first.
params.mass = p(1);
params.grav = p(2);
params.I = builtin('reshape', p(3:11), 3, 3).';  % rows were sent one after the other
params.invI = builtin('reshape', p(12:20), 3, 3).';
params.arm_length = p(21);
params.maxangle = p(24);
params.maxF = p(23);
params.minF = p(22);
params.gravity = p(2);
params.kF = p(25);
params.kM = p(26);
params.km = p(27);
params.gamma = p(28);
params.rotor_speed_min = p(29);
params.rotor_speed_max = p(30);
end


function [params, failure] = merge_nanoplus(w, params, name, declared, submission, P)
% params with the extra fields of the student's nanoplus (their gains); failure: [] or
% [code, payload...]. Each field params already has keeps the grader's value, and each one
% the student's file sets differently goes to the grader as a TEXT_PARAM record.
failure = [];
if declared == 0
  failure = [P.ERR_SETUP, error_payload(P.MODULE_NANOPLUS, 0, P.P_NOT_DICT, 0)];
  return;
end
try
  extra = builtin('feval', name);
catch err
  send_exception(w, 0, err, submission);
  failure = [error_code(err, P.ERR_SETUP), error_payload(P.MODULE_NANOPLUS)];
  return;
end
if ~builtin('isstruct', extra) || builtin('numel', extra) ~= 1
  failure = [P.ERR_SETUP, error_payload(P.MODULE_NANOPLUS, 0, P.P_NOT_DICT, 1)];
  return;
end
fields = builtin('__fieldnames__', extra);
for k = 1:builtin('numel', fields)
  key = fields{k};
  value = extra.(key);
  if ~builtin('isfield', params, key)
    params.(key) = value;
  elseif ~same_value(value, params.(key))
    quadgrader_text(w, 0, P.TEXT_PARAM, {key, value_text(value)});
  end
end
end


function same = same_value(theirs, mine)
% numpy's allclose(theirs, mine, rtol=1e-6, atol=1e-12) on the same shape (or two scalars)
same = false;
if ~(builtin('isnumeric', theirs) || builtin('islogical', theirs)) || ~builtin('isreal', theirs)
  return;
end
if ~(builtin('isequal', builtin('size', theirs), builtin('size', mine)) ...
     || (builtin('numel', theirs) == 1 && builtin('numel', mine) == 1))
  return;
end
a = builtin('double', theirs(:));
b = mine(:);
same = builtin('all', builtin('abs', a - b) <= 1e-12 + 1e-6 * builtin('abs', b));
end


function text = value_text(value)
% A value on one line, as reference/student_api.py's value_text writes it: 0.086,
% [7, 7, 10], [[0.00025, 0, 2.55e-06], [0, 0.000232, 0], ...]; a word for anything else.
if (builtin('isnumeric', value) || builtin('islogical', value)) && builtin('isreal', value) ...
   && builtin('ndims', value) == 2 && builtin('numel', value) > 0
  value = builtin('double', value);
  if builtin('numel', value) == 1
    text = builtin('sprintf', '%.6g', value);
  elseif builtin('rows', value) == 1 || builtin('columns', value) == 1
    text = ['[', joined(value(:).'), ']'];
  else
    text = '[';
    for k = 1:builtin('rows', value)
      if k > 1
        text = [text, ', '];
      end
      text = [text, '[', joined(value(k, :)), ']'];
    end
    text = [text, ']'];
  end
elseif builtin('ischar', value)
  text = ['''', cut(value(:).', 60), ''''];
else
  text = ['a ', builtin('class', value)];
end
end


function text = joined(row)
text = builtin('sprintf', '%.4g, ', row);
text = text(1:end - 2);
end


function [d, failure] = student_desired(trajectory, t, declared, w, seq, submission, P)
% The 11 numbers of the student's desired state at t (pos, vel, acc, yaw, yawdot), or
% failure = [code, payload...] (an error's text already sent): the common well-formed
% struct in one condition, anything else field by field.
d = [];
failure = [];
try
  ds = trajectory(t, 1);
catch err
  send_exception(w, seq, err, submission);
  failure = [error_code(err, P.ERR_EXCEPTION), error_payload(P.MODULE_TRAJECTORY)];
  return;
end
try
  d = [ds.pos(:); ds.vel(:); ds.acc(:); ds.yaw; ds.yawdot];
  if builtin('numel', d) == 11 && builtin('numel', ds.pos) == 3 && builtin('numel', ds.vel) == 3 ...
     && builtin('numel', ds.acc) == 3 && builtin('isa', d, 'double') && builtin('isreal', d) && d.' * d < Inf
    return;
  end
catch
end
[d, failure] = checked_desired(ds, declared, P);
end


function [d, failure] = checked_desired(ds, declared, P)
% The 11 numbers of a trajectory's desired state, or failure = [code, payload...] saying
% what is wrong (field and problem). yaw and yawdot may be left out (0), as the handout allows.
d = [];
failure = [];
if declared == 0
  failure = [P.ERR_INVALID_OUTPUT, error_payload(P.MODULE_TRAJECTORY, 0, P.P_NOT_DICT, 0)];
  return;
end
if ~builtin('isstruct', ds) || builtin('numel', ds) ~= 1
  failure = [P.ERR_INVALID_OUTPUT, error_payload(P.MODULE_TRAJECTORY, 0, P.P_NOT_DICT, 1)];
  return;
end
if ~builtin('isfield', ds, 'pos') || ~builtin('isfield', ds, 'vel') || ~builtin('isfield', ds, 'acc')
  failure = [P.ERR_INVALID_OUTPUT, error_payload(P.MODULE_TRAJECTORY, 0, P.P_MISSING_KEY, 0)];
  return;
end
parts = {ds.pos, ds.vel, ds.acc, 0, 0};
if builtin('isfield', ds, 'yaw')
  parts{4} = ds.yaw;
end
if builtin('isfield', ds, 'yawdot')
  parts{5} = ds.yawdot;
end
sizes = [3, 3, 3, 1, 1];
for k = 1:5
  [x, failure] = checked_numbers(parts{k}, sizes(k), k + 2, P.MODULE_TRAJECTORY, P);
  if ~builtin('isempty', failure)
    return;
  end
  d = [d; x];
end
end


function [c, failure] = checked_command(F, M, P)
% [F; M] as 4 numbers, or failure = [code, payload...] naming thrust F (1) or moment M (2).
c = [];
[x, failure] = checked_numbers(F, 1, 1, P.MODULE_CONTROLLER, P);
if builtin('isempty', failure)
  [y, failure] = checked_numbers(M, 3, 2, P.MODULE_CONTROLLER, P);
  c = [x; y];
end
end


function [x, failure] = checked_numbers(value, n, field, module, P)
% value as an n-by-1 double column, or failure: not numbers, complex, the wrong number of
% elements (E_VALUE: how many), or NaN/inf (E_VALUE: the first such value).
x = [];
failure = [];
if ~(builtin('isnumeric', value) || builtin('islogical', value))
  failure = [P.ERR_INVALID_OUTPUT, error_payload(module, field, P.P_NOT_NUMBERS, 0)];
elseif ~builtin('isreal', value)
  failure = [P.ERR_INVALID_OUTPUT, error_payload(module, field, P.P_COMPLEX, 0)];
elseif builtin('numel', value) ~= n
  failure = [P.ERR_INVALID_OUTPUT, error_payload(module, field, P.P_WRONG_SIZE, builtin('numel', value))];
else
  x = builtin('double', builtin('full', value(:)));
  bad = builtin('find', ~builtin('isfinite', x), 1);
  if ~builtin('isempty', bad)
    failure = [P.ERR_NON_FINITE, error_payload(module, field, 0, x(bad))];
    x = [];
  end
end
end
