#pragma once
// Occupancy-grid files in the ROS map_server convention: a YAML file with
// image, resolution, origin, occupied_thresh, free_thresh, negate and mode,
// beside a PGM or PNG image (read with stb_image).

#include <string>

#include "autodrive/map/occupancy_grid.hpp"

namespace autodrive::map {

enum class MapMode { kTrinary, kScale, kRaw };

struct MapMetadata {
  std::string image;             ///< path relative to the YAML file (or absolute)
  double resolution_m{0.05};     ///< cell size [m/cell]
  Pose2 origin;                  ///< pose of the lower-left pixel; yaw must be 0
  double occupied_thresh{0.65};  ///< occupancy probability above which a cell is occupied
  double free_thresh{0.196};     ///< below which it is free
  bool negate{false};
  MapMode mode{MapMode::kTrinary};

  void validate(const std::string& where) const;
};

/// Loads a map YAML and its image. Throws autodrive::Error naming the file and
/// the field (missing file, image that does not decode, wrong type or range,
/// zero or negative resolution, ...).
OccupancyGrid load_map(const std::string& yaml_path);

/// Parses only the YAML part.
MapMetadata load_map_metadata(const std::string& yaml_path);

/// Converts pixel values (row 0 at the top, as in the image) by map_server's rules.
OccupancyGrid grid_from_pixels(const unsigned char* gray, const unsigned char* alpha, int width, int height,
                               const MapMetadata& meta);

/// Writes `<yaml_path>` and its image (PGM, or PNG if the image name ends in
/// .png) like map_server's map_saver: occupied 0, free 254, unknown 205.
void save_map(const OccupancyGrid& grid, const std::string& yaml_path, const std::string& image_name = "");

}  // namespace autodrive::map
