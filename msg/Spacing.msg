# metrics_node: spacing of the sown seeds' final positions and of the seeds' positions at t1
# (before covering) (topic metrics/spacing, latched).
Header header
SpacingStats final_positions
SpacingStats t1_positions
