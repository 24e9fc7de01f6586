# Everything exactly at a limit is accepted: a 5 MiB file and a folder 16 levels deep; and
# a file the course has no use for (a Matlab script) is copied and hashed like any other.
verdict: ok
message: "reached the stop"
build:
  - file: data/table.bin
    size: 5242880
  - tree: n
    depth: 16
    leaf: deep.txt
  - file: plot_results.m
    text: "plot(t, x);\n"
