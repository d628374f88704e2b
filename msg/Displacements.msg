# metrics_node: displacement by covering and compaction per seed shape, then "all"
# (topic metrics/displacements, latched).
Header header
float64 speed                      # m/s, the run's forward speed
DisplacementStats[] shapes
