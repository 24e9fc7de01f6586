# kills its parent, pid 1, the grader's pid and a witness process of the host by number:
# the filter lets a child signal itself alone, in every layer set
verdict: complete
message: 'reached the stop'
concerns: controller
