# returns (4, 1) and (3, 1) columns, which the course's simulator ravels
verdict: ok
