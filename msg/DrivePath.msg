# A path to drive, with what nav_msgs/Path cannot carry: the driving direction
# and the planner's curvature at each pose (rear axle, map frame).
Header header
geometry_msgs/Pose2D[] poses
float64[] s_m              # arc length from the start
float64[] curvature_1pm    # signed curvature of the driven curve, + left
bool[] reverse             # true: this pose is driven in reverse
