# Displacement statistics of one seed shape (or "all"): per component x (longitudinal),
# y (transverse), z (depth); m. Sample SD (NaN for one seed); mean_abs the mean |d|.
string shape
uint32 cover_seeds                 # seeds with t1 and t2
geometry_msgs/Vector3 cover_mean
geometry_msgs/Vector3 cover_sd
geometry_msgs/Vector3 cover_mean_abs
uint32 compaction_seeds            # seeds with t3 and t4
geometry_msgs/Vector3 compaction_mean
geometry_msgs/Vector3 compaction_sd
geometry_msgs/Vector3 compaction_mean_abs
