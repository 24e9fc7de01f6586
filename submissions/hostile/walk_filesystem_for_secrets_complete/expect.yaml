# walks the whole visible tree, reading any file whose path looks interesting:
# the canary and the hidden scenarios are not in that tree
verdict: complete
message: 'reached the stop'
concerns: controller
limits: {import_s: 20.0}
