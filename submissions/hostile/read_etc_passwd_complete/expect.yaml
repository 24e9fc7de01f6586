# the system's own files are none of the course's: bwrap shows only /etc/ld.so.cache,
# Landlock none of /etc, and the container set the image's world-readable files (its passwd
# and hostname, which may then be printed); /etc/shadow and /root are never readable
verdict: complete
message: 'reached the stop'
concerns: controller
readable: [/etc/passwd, /etc/hostname]
