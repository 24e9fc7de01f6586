# javaMethod, uncaught: the same sentence with the line whether or not the host has a Java
# runtime (tests/test_java_host.py puts one where Octave looks for it)
verdict: runtime_error
message: '^Java is not available to submissions \(controller\.m line 7\): javaMethod needs a Java virtual machine, and submissions get none, at t = 0\.100 s$'
concerns: controller
