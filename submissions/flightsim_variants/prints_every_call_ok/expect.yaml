# prints two lines on every control call: flown, the prints kept as its output
verdict: ok
stdout: '^t 0\.0 u1 '
