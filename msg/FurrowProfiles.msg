# metrics_node: the furrow profiles taken so far (topic metrics/furrow, latched).
Header header
FurrowProfile[] profiles
