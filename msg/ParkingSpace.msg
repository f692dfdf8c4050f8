# A parking space of the lot: centre pose (yaw = heading of a van parked forward-in).
string id
string type            # perpendicular, parallel
geometry_msgs/Pose2D pose
float64 length_m
float64 width_m
bool occupied
