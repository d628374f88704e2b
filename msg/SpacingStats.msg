# Longitudinal spacing along the row (include/virtual_planter/metrics/spacing.hpp): m and %.
uint32 seeds
uint32 spacings
float64 target                     # x_ref, m
float64 mean                       # m
float64 sd                         # m, sample SD
float64 cv                         # %
float64 uniformity                 # %, 100 - CV (the study's ratio of SD and mean)
float64 multiples                  # %, spacings <= 0.5 x_ref (ISO 7256-1, Kachman and Smith 1995)
float64 misses                     # %, spacings > 1.5 x_ref
float64 quality_of_feed            # %, 100 - multiples - misses
float64 precision                  # %, SD of the spacings in (0.5, 1.5] x_ref over x_ref
float64[] values                   # the spacings, m, in row order
bool valid                         # false: fewer than two seeds
string note                        # what could not be computed and why
