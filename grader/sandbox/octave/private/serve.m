function serve(r, w, params, names, outputs, submission)
% SERVE  The bootstrap's loop: one frame in, one frame out, until the grader says BYE or
% closes its end. r, w: the request and reply streams; params: the struct the controller
% gets; names: the functions' file names {controller, trajectory}; outputs: the outputs
% each declares; submission: its directory.
%
% Octave pays for every expression it evaluates, so the common case takes as few as it
% can: qd comes from one slice of the frame, a well-formed return is written into a copy
% of a preallocated reply (the slots enforce the sizes, and a conversion or an error
% sends it the checked way; NaN and Inf in F and M the grader finds itself), and Octave's
% functions are called directly. The bootstrap
% calls this loop only when start-up found none of the functions it calls directly
% shadowed by a file on the path; otherwise serve_builtin, the same loop with each of
% those calls through builtin(), written from this file by grader/sandbox/octave_files.py.
% Private to the bootstrap's directory: no file of a submission can stand in for it.
P = quadgrader_protocol();
global QUADGRADER_SEQ__  % the request being answered, for the stand-ins' notes (quadgrader_note.m)
MAGIC = P.MAGIC;
TICK = P.TICK;
SAMPLE = P.SAMPLE;
controller = builtin('str2func', names{1});  % a handle: the student's function by its file's name
trajectory = [];
if ~builtin('isempty', names{2})
  trajectory = builtin('str2func', names{2});
end
QD_FIELDS = {'pos'; 'vel'; 'quat'; 'omega'; 'euler'; 'pos_des'; 'vel_des'; 'acc_des'; 'yaw_des'; 'yawdot_des'};
QD_SIZES = [3; 3; 4; 3; 3; 3; 3; 3; 1; 1];  % frame values 7:33 in this order (protocol.py's TICK)
reply = [MAGIC; 0; P.REPLY; 0; builtin('zeros', P.PAYLOAD_VALUES, 1)];
D0 = builtin('zeros', 11, 1);
seq = 0;
while true
  v = fread(r, 36, 'double');
  if numel(v) < 36 || v(1) ~= MAGIC
    if numel(v) > 0
      send_frame(w, seq + 1, P.ERROR, P.ERR_BAD_REQUEST, []);
      finish(1);
    end
    return;  % the grader closed its end
  end
  seq = v(2);
  QUADGRADER_SEQ__ = seq;
  if v(3) == TICK
    if ~v(6)
      % the student's trajectory: a well-formed struct fills its slots, anything else is checked
      try
        ds = trajectory(v(5), 1);
      catch err
        send_exception(w, seq, err, submission);
        send_frame(w, seq, P.ERROR, error_code(err, P.ERR_EXCEPTION), error_payload(P.MODULE_TRAJECTORY));
        continue;
      end
      ok = false;
      try
        d = D0;
        d(1:3, 1) = ds.pos;  % two subscripts: an empty value is an error, never a deletion
        d(4:6, 1) = ds.vel;
        d(7:9, 1) = ds.acc;
        d(10, 1) = ds.yaw;
        d(11, 1) = ds.yawdot;
        ok = isreal(d) && d.' * d < Inf;
      catch
      end
      if ~ok
        [d, failure] = checked_desired(ds, outputs(2), P);
        if ~builtin('isempty', failure)
          send_frame(w, seq, P.ERROR, failure(1), failure(2:end));
          continue;
        end
      end
      v(23:33) = d;
      reply(9:19) = d;
    end
    qd = {cell2struct(mat2cell(v(7:33), QD_SIZES, 1), QD_FIELDS, 1)};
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
      out = reply;
      out(2) = seq;
      out(5, 1) = F;       % one number, three: the slots take nothing else
      out(6:8, 1) = M;
      if isreal(out)       % (a NaN or Inf among them is the grader's to find: remote_pilot.py)
        fwrite(w, out, 'double');
        fflush(w);
        continue;
      end
    catch
    end
    [c, failure] = checked_command(F, M, P);
    if ~builtin('isempty', failure)
      send_frame(w, seq, P.ERROR, failure(1), failure(2:end));
      continue;
    end
    out = reply;
    out(2) = seq;
    out(5:8) = c;
    send_frame(w, seq, P.REPLY, 0, out(5:end));
  elseif v(3) == SAMPLE
    [d, failure] = student_desired(trajectory, v(5), outputs(2), w, seq, submission, P);
    if ~builtin('isempty', failure)
      send_frame(w, seq, P.ERROR, failure(1), failure(2:end));
      continue;
    end
    send_frame(w, seq, P.REPLY, 0, d);
  elseif v(3) == P.BYE
    return;
  else
    send_frame(w, seq, P.ERROR, P.ERR_BAD_REQUEST, []);
  end
end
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
