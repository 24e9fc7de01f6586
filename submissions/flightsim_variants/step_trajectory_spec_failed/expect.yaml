# a 'carrot': the desired x is the next waypoint for the whole leg, so it starts at the end
# of the line (on the course's cube, submissions with more legs jump from point to point)
verdict: spec_failed
reason: 'starts at \(1, 0, 1\), expected \(0, 0, 1\)'
