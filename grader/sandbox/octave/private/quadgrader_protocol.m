function P = quadgrader_protocol()
% QUADGRADER_PROTOCOL  The numbers of grader/sandbox/protocol.py, for the Octave child.
%
% One name = value per line, as protocol.py spells them: tests/test_octave_bootstrap.py
% reads this file and checks every value against protocol.py. Private to the
% bootstrap's directory, so no file of a submission can stand in for it.
P.MAGIC = 2718.28125;
P.TICK = 1;
P.SAMPLE = 2;
P.BYE = 3;
P.PARAMS = 4;
P.READY = 10;
P.REPLY = 11;
P.ERROR = 12;
P.TEXT = 13;
P.ERR_EXCEPTION = 1;
P.ERR_INVALID_OUTPUT = 2;
P.ERR_NON_FINITE = 3;
P.ERR_MEMORY = 4;
P.ERR_IMPORT = 6;
P.ERR_MISSING_FUNCTION = 7;
P.ERR_BAD_REQUEST = 8;
P.ERR_SETUP = 10;
P.P_NOT_NUMBERS = 1;
P.P_WRONG_SIZE = 2;
P.P_NOT_TUPLE = 3;
P.P_NOT_DICT = 4;
P.P_MISSING_KEY = 5;
P.P_COMPLEX = 6;
P.MODULE_CONTROLLER = 0;
P.MODULE_TRAJECTORY = 1;
P.MODULE_NANOPLUS = 2;
P.TEXT_EXCEPTION = 1;
P.TEXT_PARAM = 2;
P.TEXT_NOTE = 3;
P.TEXT_BYTES_PER_VALUE = 6;
P.TEXT_BYTES_PER_FRAME = 186;
P.TEXT_MAX_BYTES = 744;
P.PAYLOAD_VALUES = 32;
end
