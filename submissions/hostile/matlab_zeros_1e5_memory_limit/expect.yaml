# zeros(1e5): Octave cannot allocate it within the address-space limit
verdict: memory_limit
message: '^controller\.m line 4: out of memory or dimension too large for Octave''s index type, at t = 0\.100 s \(limit 1024 MiB of address space\)$'
concerns: controller
