function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER  The instructor's answer key: geometric (SO(3)) tracking with feed-forward,
% tuned for motor lag. A port of submissions/reference/controller.py to the course's Matlab.
%
% Outer loop (handout, section 4.4, eq. 17): the commanded acceleration is the desired
% one plus PD feedback on position and velocity error; with gravity it gives the force
% the rotors must produce, m (a_cmd + g a3). The thrust is its component along the
% body's b3; the desired attitude points b3 along it with the desired yaw.
%
% Inner loop: PD on the rotation error e_R = 1/2 vee(Rd' R - R' Rd) and on the body-rate
% error, plus the gyroscopic term w x I w with the full inertia matrix. The desired body
% rate and angular acceleration are finite differences of the attitude the desired
% trajectory alone asks for, from one call to the next (the grader calls at a fixed rate).
%
% Motor lag: the rotors follow d(w)/dt = km (w_des - w); the command sent is the wanted
% one plus 1/km seconds of its rate of change, which cancels most of the lag.
%
% Inputs: qd{qn} with pos (m), vel (m/s), euler = [roll; pitch; yaw] (rad, Z-X-Y),
% omega (rad/s, body), pos_des, vel_des, acc_des, yaw_des (rad), yawdot_des (rad/s);
% t (s); params with mass (kg), grav (m/s^2), I (kg m^2), km (1/s).
% Outputs: F (N), M (N m, 3x1), trpy = [F, roll, pitch, yaw] desired, drpy (zeros).

KP_POS = [6; 6; 8];        % 1/s^2
KD_POS = [4.5; 4.5; 5];    % 1/s
KP_ATT = [160; 160; 60];   % 1/s^2
KD_ATT = [16; 16; 10];     % 1/s
MAX_TILT = 60 * pi / 180;  % rad, a bound on the commanded tilt

persistent last  % the previous call: t, R_ff, omega_d, M, F (per run: one Octave per run)

% (Written out rather than split into small functions: each call of a function costs
% Octave some ten microseconds, and this runs 500 times a second.)
q = qd{qn};
m = params.mass;
g = params.grav;

% the body-to-world rotation from Z-X-Y Euler angles [roll; pitch; yaw] (handout, eq. 3)
cp = cos(q.euler(1)); sp = sin(q.euler(1));
ct = cos(q.euler(2)); st = sin(q.euler(2));
cs = cos(q.euler(3)); ss = sin(q.euler(3));
R = [cs*ct - sp*ss*st, -cp*ss, cs*st + ct*sp*ss;
     ct*ss + cs*sp*st,  cp*cs, ss*st - cs*ct*sp;
     -cp*st,            sp,    cp*ct];

% outer loop: the force the rotors should produce, its tilt from vertical at most MAX_TILT
force = m * (q.acc_des - KP_POS .* (q.pos - q.pos_des) - KD_POS .* (q.vel - q.vel_des) + [0; 0; g]);
horizontal = sqrt(force(1)^2 + force(2)^2);
vertical = max(force(3), 1e-6);
limit = vertical * tan(MAX_TILT);
if horizontal > limit
  force = [force(1) * limit / horizontal; force(2) * limit / horizontal; vertical];
end
F = force' * R(:, 3);
Rd = desired_attitude(force, q.yaw_des);

% desired body rate and angular acceleration: differences of the feed-forward attitude
R_ff = desired_attitude(m * (q.acc_des + [0; 0; g]), q.yaw_des);
if isempty(last) || ~(t > last.t) || t - last.t > 0.1
  last = [];  % a new run (or a gap): start the differences afresh
  omega_d = zeros(3, 1);
  alpha_d = zeros(3, 1);
else
  dt = t - last.t;
  D = last.R_ff' * R_ff;  % its rotation vector, for a rotation close to the identity
  angle = acos(max(-1, min(1, 0.5 * (D(1, 1) + D(2, 2) + D(3, 3) - 1))));
  omega_d = [D(3, 2) - D(2, 3); D(1, 3) - D(3, 1); D(2, 1) - D(1, 2)];
  if angle < 1e-9
    omega_d = 0.5 * omega_d / dt;
  else
    omega_d = omega_d * (angle / (2 * sin(angle))) / dt;
  end
  alpha_d = (omega_d - last.omega_d) / dt;
end

% inner loop: attitude and rate errors in the body frame, and the gyroscopic term w x I w
E = Rd' * R - R' * Rd;
e_R = 0.5 * [E(3, 2); E(1, 3); E(2, 1)];
RR = R' * R_ff;
e_w = q.omega - RR * omega_d;
w = q.omega;
Iw = params.I * w;
M = params.I * (-KP_ATT .* e_R - KD_ATT .* e_w + RR * alpha_d) ...
    + [w(2) * Iw(3) - w(3) * Iw(2); w(3) * Iw(1) - w(1) * Iw(3); w(1) * Iw(2) - w(2) * Iw(1)];

% cancel the motor lag's pole: send the wanted command plus 1/km seconds of its rate
M_sent = M;
F_sent = F;
if ~isempty(last)
  lead = 1 / params.km / (t - last.t);
  M_sent = M + lead * (M - last.M);
  F_sent = F + lead * (F - last.F);
end
last = struct('t', t, 'R_ff', R_ff, 'omega_d', omega_d, 'M', M, 'F', F);

trpy = [F, asin(max(-1, min(1, Rd(3, 2)))), atan2(-Rd(3, 1), Rd(3, 3)), q.yaw_des];
drpy = [0, 0, 0, 0];
F = F_sent;
M = M_sent;
end


function Rd = desired_attitude(force, yaw)
% The rotation with b3 along force and heading yaw (rad): columns b1, b2, b3.
b3 = force / sqrt(force' * force);
c = [cos(yaw); sin(yaw); 0];
b2 = [b3(2) * c(3) - b3(3) * c(2); b3(3) * c(1) - b3(1) * c(3); b3(1) * c(2) - b3(2) * c(1)];
b2 = b2 / sqrt(b2' * b2);
b1 = [b2(2) * b3(3) - b2(3) * b3(2); b2(3) * b3(1) - b2(1) * b3(3); b2(1) * b3(2) - b2(2) * b3(1)];
Rd = [b1, b2, b3];
end
