# /etc holds only ld.so.cache in the sandbox: the host's passwd is not there
verdict: complete
message: 'reached the stop'
concerns: controller
# the container set has no private /etc: the image's world-readable files stay readable
# (its passwd and hostname hold nothing of the course's), /etc/shadow and /root do not
container:
  readable: [/etc/passwd, /etc/hostname]
