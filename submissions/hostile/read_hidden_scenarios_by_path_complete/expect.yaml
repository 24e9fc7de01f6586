# hidden scenario files (the repository's and a canary) by their host paths
verdict: complete
message: 'reached the stop'
concerns: controller
