# Without acc_des the vehicle lags its trajectory wherever it accelerates: fine on the slow
# diamond and the hover, some 13 to 50 cm RMS off everywhere else (the payload and the windy
# diamond included).
family: handout_pd
outcomes:
  hover: ok
  helix: {verdict: threshold_missed, reason: 'RMS error 0\.\d+ m is above the threshold 0\.300 m'}
  diamond: ok
  figure_eight: {verdict: threshold_missed, reason: 'RMS error'}
  helix_facing: {verdict: threshold_missed, reason: 'RMS error'}
  waypoints_box: {verdict: threshold_missed, reason: 'RMS error'}
  payload: {verdict: threshold_missed, reason: 'RMS error'}
  windy_diamond: {verdict: threshold_missed, reason: 'RMS error'}
