function params = nanoplus()
% NANOPLUS  Your parameters: add the gains your controller reads as params.<name>.
%
% The grader flies its own Nano+ (handout, section 3): the physical fields it passes
% (mass, grav, I, invI, arm_length, maxangle, maxF, minF, ...) always keep the grader's
% values, and the report lists any that this file sets differently. Every other field
% you add here reaches your controller, as in the course's simulator.

params = struct();
% params.Kp = [10; 10; 20];   % for example: position gains, 1/s^2
end
