# metrics_node: every seed followed so far (topic metrics/seed_events, latched).
Header header                      # stamp = sim time of the last seed state used
SeedEvent[] seeds
