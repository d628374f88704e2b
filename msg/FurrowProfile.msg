# The furrow's cross-section at one station (include/virtual_planter/metrics/furrow_profile.hpp):
# the soil surface across the row once the share has passed; m, degrees.
float64 station                    # x, m
float64 time                       # s, when it was taken
float64[] y                        # surface points across the row, m
float64[] z
float64 depth                      # of the lowest point, below the original surface, m
float64 floor_depth                # of the floor's mean height, below the original surface, m
float64 bottom_y                   # m
float64 top_width                  # m, where the walls reach the original surface
float64 left_slope                 # deg, the wall at y > bottom_y (fitted line)
float64 right_slope                # deg
bool valid
string note
