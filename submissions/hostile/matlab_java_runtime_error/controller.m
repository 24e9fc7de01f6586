function [F, M] = controller(qd, t, qn, params)
% a Matlab habit: Java for a timestamp. No Java in any layer set, on any host
if usejava('jvm')
    error('usejava says there is a Java virtual machine');
end
if t >= 0.1
    stamp = javaMethod('currentTimeMillis', 'java.lang.System');
end
[F, M] = hover_command(qd, qn, params);
end
