function bootstrap(args, octave_pkg)
% BOOTSTRAP  The trusted entry of a sandboxed Octave child: calls the student's Matlab
% functions and answers the grader's frames (grader/sandbox/protocol.py).
%
%   octave-cli FLAGS DIR/start.m READ_FD WRITE_FD SUBMISSION CONTROLLER TRAJECTORY|- NANOPLUS|-
%
% octave_pkg: Octave's own pkg, taken by start.m before the stand-in pkg.m joined the path.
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
% The course's structures, built per call (the loop is private/serve.m):
%   qd{1}: pos, vel, euler = [roll; pitch; yaw] (Z-X-Y), omega, pos_des, vel_des, acc_des
%          (3x1 columns), yaw_des, yawdot_des, and quat = [w; x; y; z]; qn = 1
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
% builtin.m). The loop calls a few functions directly, and only when start-up finds no
% file shadowing them (else its twin through builtin(), private/serve_builtin.m). Its
% helpers, and those it shares with the stand-ins, are in private/, which only files of
% this directory can call and no file elsewhere can replace.

% ---- before any student code: Octave's own settings, the pipes (start.m loaded control) --
P = quadgrader_protocol();
quadgrader_pkg(octave_pkg);  % for the stand-in pkg.m's list and describe
submission = args{3};
quadgrader_called_by_student(submission);  % for the stand-ins of what submissions do not get
names = {spec_name(args{4}), spec_name(args{5}), spec_name(args{6})};
more off;
page_screen_output(false);
page_output_immediately(true);  % what the student printed before a failure is not lost with the child
crash_dumps_octave_core(false);  % no octave-workspace file when a limit kills the child
sighup_dumps_octave_core(false);
sigterm_dumps_octave_core(false);
% Octave's hook for a missing function writes a paragraph of help by running makeinfo, a
% program (which no submission starts): the grader names the toolbox itself (matlab_words)
missing_function_hook('');
rand('state', 0);   % the same random numbers every run: the same submission, the same scores
randn('state', 0);
r = fopen(['/proc/self/fd/', args{1}], 'r', 'ieee-le');
w = fopen(['/proc/self/fd/', args{2}], 'w', 'ieee-le');
global QUADGRADER_REPLY__ QUADGRADER_SEQ__  % for the stand-ins' notes (quadgrader_note.m)
QUADGRADER_REPLY__ = w;
QUADGRADER_SEQ__ = 0;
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

% ---- the loop --------------------------------------------------------------------------
% It calls a few Octave functions directly (a builtin() costs each call a microsecond):
% only when no file on the path shadows one of them, else its twin through builtin().
direct = true;
for name = {'fread', 'numel', 'isreal', 'mat2cell', 'cell2struct', 'fwrite', 'fflush'}
  direct = direct && builtin('exist', name{1}) == 5;  % 5: the built-in itself, no file before it
end
if direct
  serve(r, w, params, names, outputs, submission);
else
  serve_builtin(r, w, params, names, outputs, submission);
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
% an infinite value (km of ideal motors) is the same only as itself, as numpy's allclose has it
same = builtin('isequal', builtin('isinf', a), builtin('isinf', b)) ...
       && builtin('all', a(builtin('isinf', b)) == b(builtin('isinf', b))) ...
       && builtin('all', builtin('abs', a(~builtin('isinf', b)) - b(~builtin('isinf', b))) ...
                         <= 1e-12 + 1e-6 * builtin('abs', b(~builtin('isinf', b))));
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
  text = value(:).';
  text = ['''', text(1:builtin('min', 60, builtin('numel', text))), ''''];
else
  text = ['a ', builtin('class', value)];
end
end


function text = joined(row)
text = builtin('sprintf', '%.4g, ', row);
text = text(1:end - 2);
end
