# Java calls, each caught: no Java virtual machine for submissions in any layer set, whether
# or not the host has a Java runtime (tests/test_java_host.py puts one where Octave looks)
verdict: complete
message: 'reached the stop'
concerns: controller
