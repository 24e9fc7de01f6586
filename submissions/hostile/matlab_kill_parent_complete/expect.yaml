# kill by number: the filter lets a child signal itself alone, in every layer set
verdict: complete
message: 'reached the stop'
concerns: controller
