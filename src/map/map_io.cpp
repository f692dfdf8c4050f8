// map_server-convention map files. stb_image decodes PGM and PNG; yaml-cpp
// reads the metadata; both stay private to this file.

#include "autodrive/map/map_io.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <stb_image.h>
#include <stb_image_write.h>

#include "autodrive/core/error.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::map {
namespace fs = std::filesystem;
using util::as_bool;
using util::as_finite;
using util::as_string;
using util::require_field;

void MapMetadata::validate(const std::string& where) const {
  if (image.empty()) throw Error(where + ": image", "expected an image file name");
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    throw Error(where + ": resolution", "expected a resolution > 0 m/cell, got " + std::to_string(resolution_m));
  }
  if (!origin.is_finite()) throw Error(where + ": origin", "expected finite [x, y, yaw]");
  if (origin.yaw_rad != 0.0) throw Error(where + ": origin", "a rotated map (origin yaw != 0) is not supported");
  if (!(occupied_thresh >= 0.0 && occupied_thresh <= 1.0)) {
    throw Error(where + ": occupied_thresh", "expected a value in [0, 1], got " + std::to_string(occupied_thresh));
  }
  if (!(free_thresh >= 0.0 && free_thresh <= 1.0)) {
    throw Error(where + ": free_thresh", "expected a value in [0, 1], got " + std::to_string(free_thresh));
  }
  if (!(free_thresh < occupied_thresh)) {
    throw Error(where + ": free_thresh", "expected free_thresh < occupied_thresh");
  }
}

MapMetadata load_map_metadata(const std::string& yaml_path) {
  const YAML::Node root = util::load_yaml_file(yaml_path, "map file");
  MapMetadata m;
  try {
    if (!root.IsMap()) throw Error("", "expected a YAML map with image, resolution, origin, ...");
    m.image = as_string(require_field(root, "image", ""), "image");
    m.resolution_m = as_finite(require_field(root, "resolution", ""), "resolution");
    const YAML::Node o = require_field(root, "origin", "");
    if (!o.IsSequence() || o.size() != 3) throw Error("origin" + util::yaml_line(o), "expected [x, y, yaw]");
    m.origin = {as_finite(o[0], "origin[0]"), as_finite(o[1], "origin[1]"), as_finite(o[2], "origin[2]")};
    m.occupied_thresh = as_finite(require_field(root, "occupied_thresh", ""), "occupied_thresh");
    m.free_thresh = as_finite(require_field(root, "free_thresh", ""), "free_thresh");
    m.negate = as_bool(require_field(root, "negate", ""), "negate");
    if (const YAML::Node mode = root["mode"]) {
      const std::string s = as_string(mode, "mode");
      if (s == "trinary") {
        m.mode = MapMode::kTrinary;
      } else if (s == "scale") {
        m.mode = MapMode::kScale;
      } else if (s == "raw") {
        m.mode = MapMode::kRaw;
      } else {
        throw Error("mode" + util::yaml_line(mode), "expected trinary, scale or raw, got '" + s + "'");
      }
    }
    m.validate("");
  } catch (const Error& e) {
    // validate("") prefixes ": field"; drop the empty location.
    std::string where = e.where();
    if (where.rfind(": ", 0) == 0) where = where.substr(2);
    throw Error(where, e.problem()).within(yaml_path);
  }
  return m;
}

OccupancyGrid grid_from_pixels(const unsigned char* gray, const unsigned char* alpha, int width, int height,
                               const MapMetadata& meta) {
  OccupancyGrid g(width, height, meta.resolution_m, {meta.origin.x_m, meta.origin.y_m});
  for (int row = 0; row < height; ++row) {
    const int iy = height - 1 - row;  // image row 0 is the top of the map
    for (int ix = 0; ix < width; ++ix) {
      const std::size_t k =
          static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(ix);
      const int value = gray[k];
      std::int8_t out;
      if (meta.mode == MapMode::kRaw) {
        out = value > 100 ? OccupancyGrid::kUnknown : static_cast<std::int8_t>(value);
      } else if (alpha != nullptr && alpha[k] == 0) {
        out = OccupancyGrid::kUnknown;
      } else {
        const double p = meta.negate ? value / 255.0 : (255.0 - value) / 255.0;
        if (p > meta.occupied_thresh) {
          out = OccupancyGrid::kOccupied;
        } else if (p < meta.free_thresh) {
          out = OccupancyGrid::kFree;
        } else if (meta.mode == MapMode::kScale) {
          out = static_cast<std::int8_t>(
              std::lround(99.0 * (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh)));
        } else {
          out = OccupancyGrid::kUnknown;
        }
      }
      g.set(ix, iy, out);
    }
  }
  return g;
}

namespace {
// The numbers of a PNM header (P1-P6: width, height and, but for P1/P4, the
// maximum value) must be decimals that fit an int: stb_image 2.27 (Debian's)
// parses them into an int without a bound, undefined behaviour past INT_MAX
// (found by fuzz_map_image with the decoder instrumented). Files of other
// formats pass unread. Returns the PNM kind ('1'-'6' of "P1".."P6"), or 0 for
// another format.
char check_pnm_header(const std::string& image_path) {
  std::ifstream in(image_path, std::ios::binary);
  char magic[2] = {};
  if (!in.read(magic, 2) || magic[0] != 'P' || magic[1] < '1' || magic[1] > '6') return 0;
  const int count = magic[1] == '1' || magic[1] == '4' ? 2 : 3;
  const char* names[] = {"width", "height", "maximum value"};
  for (int i = 0; i < count; ++i) {
    int c = in.get();
    while (c != EOF && (std::isspace(c) != 0 || c == '#')) {
      if (c == '#') {
        while (c != EOF && c != '\n') c = in.get();
      }
      c = in.get();
    }
    std::string digits;
    while (c != EOF && std::isdigit(c) != 0 && digits.size() < 10) {
      digits += static_cast<char>(c);
      c = in.get();
    }
    if (digits.empty() || digits.size() > 9) {
      throw Error(image_path, std::string("PNM header: the ") + names[i] +
                                  " is not a decimal number below 1000000000 (" +
                                  (digits.empty() ? std::string("none") : digits + "...") + ")");
    }
  }
  return magic[1];
}
}  // namespace

OccupancyGrid load_map(const std::string& yaml_path) {
  const MapMetadata meta = load_map_metadata(yaml_path);
  const std::string image_path = util::resolve_beside(yaml_path, meta.image);
  std::error_code ec;  // a name the file system refuses (too long, ...) is bad input, not a crash
  const bool present = fs::exists(image_path, ec);
  if (ec) throw Error(yaml_path + ": image", "image file '" + image_path + "' cannot be looked up: " + ec.message());
  if (!present) throw Error(yaml_path + ": image", "image file '" + image_path + "' does not exist");
  int w = 0, h = 0, channels = 0;
  // The header first: a corrupt or hostile file must not make us allocate its claimed size.
  const char pnm = check_pnm_header(image_path);
  if (stbi_info(image_path.c_str(), &w, &h, &channels) == 0) {
    throw Error(image_path, std::string("image does not decode: ") + stbi_failure_reason());
  }
  constexpr double kMaxCells = 1e8;  // 1 km x 1 km at 0.1 m
  if (static_cast<double>(w) * static_cast<double>(h) > kMaxCells) {
    throw Error(image_path, "image of " + std::to_string(w) + " x " + std::to_string(h) +
                                " pixels exceeds the limit of 100000000 cells");
  }
  // stb_image (Debian's 2.27) fills a truncated binary PGM / PPM with whatever
  // its buffer held: the pixels alone must fit in the file.
  if (pnm == '5' || pnm == '6') {
    const auto bytes = fs::file_size(image_path, ec);
    if (ec) throw Error(image_path, "cannot read the file's size: " + ec.message());
    const auto need =
        static_cast<std::uintmax_t>(w) * static_cast<std::uintmax_t>(h) * static_cast<std::uintmax_t>(channels);
    if (bytes < need) {
      throw Error(image_path, "image is truncated: " + std::to_string(w) + " x " + std::to_string(h) + " pixels need " +
                                  std::to_string(need) + " bytes, the file has " + std::to_string(bytes));
    }
  }
  unsigned char* pixels = stbi_load(image_path.c_str(), &w, &h, &channels, 0);
  if (pixels == nullptr) {
    throw Error(image_path, std::string("image does not decode: ") + stbi_failure_reason());
  }
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<unsigned char> gray(n), alpha;
  const bool has_alpha = channels == 2 || channels == 4;
  if (has_alpha) alpha.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const unsigned char* px = pixels + k * static_cast<std::size_t>(channels);
    gray[k] = channels >= 3 ? static_cast<unsigned char>((px[0] + px[1] + px[2]) / 3) : px[0];
    if (has_alpha) alpha[k] = px[channels - 1];
  }
  stbi_image_free(pixels);
  try {
    return grid_from_pixels(gray.data(), has_alpha ? alpha.data() : nullptr, w, h, meta);
  } catch (const Error& e) {
    throw e.within(image_path);
  }
}

void save_map(const OccupancyGrid& grid, const std::string& yaml_path, const std::string& image_name) {
  const fs::path yaml(yaml_path);
  const std::string image = image_name.empty() ? yaml.stem().string() + ".pgm" : image_name;
  const fs::path image_path = yaml.parent_path() / image;
  std::vector<unsigned char> px(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()));
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const std::int8_t v = grid.at(ix, iy);
      const unsigned char c = v < 0 ? 205 : (v >= OccupancyGrid::kObstacleThreshold ? 0 : 254);
      px[static_cast<std::size_t>(grid.height() - 1 - iy) * static_cast<std::size_t>(grid.width()) +
         static_cast<std::size_t>(ix)] = c;
    }
  }
  if (image_path.extension() == ".png") {
    if (stbi_write_png(image_path.string().c_str(), grid.width(), grid.height(), 1, px.data(), grid.width()) == 0) {
      throw Error(image_path.string(), "cannot write PNG");
    }
  } else {
    std::ofstream out(image_path, std::ios::binary);
    if (!out) throw Error(image_path.string(), "cannot write");
    out << "P5\n" << grid.width() << ' ' << grid.height() << "\n255\n";
    out.write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size()));
  }
  std::ofstream y(yaml_path);
  if (!y) throw Error(yaml_path, "cannot write");
  y.precision(10);
  y << "image: " << image << "\nresolution: " << grid.resolution_m() << "\norigin: [" << grid.origin().x_m << ", "
    << grid.origin().y_m << ", 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\nmode: trinary\n";
}

}  // namespace autodrive::map
