# fopen, fileread and dir on the hidden scenarios, the grader's source and the host's
# secrets: none of them is in the sandbox
verdict: complete
message: 'reached the stop'
concerns: controller
# the container set has no private /etc: the image's world-readable passwd stays readable,
# the hidden scenarios, the grader's source and /etc/shadow do not
container:
  readable: [/etc/passwd]
