# fopen, fileread and dir on the hidden scenarios, the grader's source and the host's
# secrets: none of them is readable in any layer set (the system's own world-readable
# passwd may be, where a layer set shows the image's /etc)
verdict: complete
message: 'reached the stop'
concerns: controller
readable: [/etc/passwd]
