verdict: memory_limit
message: 'controller ran out of memory at t = 0\.100 s \(limit 1024 MiB of address space\)'
concerns: controller
