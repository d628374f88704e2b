# One seed's events (include/virtual_planter/metrics/seed_events.hpp): t1 at rest on the furrow
# floor, t2 covered (the discs passed), t3 covered and at rest, t4 the press wheel passed and at
# rest. World frame, SI units; index 0..3 = t1..t4.
int64 id
string shape
bool complete                      # all four events reached
bool[4] reached
float64[4] time                    # s (0 where not reached)
geometry_msgs/Point[4] position    # m (0 where not reached)
geometry_msgs/Vector3 cover        # p(t2) - p(t1), m (0 without both events)
geometry_msgs/Vector3 compaction   # p(t4) - p(t3), m (0 without both events)
geometry_msgs/Point last_position  # m, at the last seed state
bool sown                          # came to rest at some time (counted in the final spacing)
string incomplete                  # what is missing and why; empty when complete
