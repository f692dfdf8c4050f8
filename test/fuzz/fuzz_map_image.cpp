// libFuzzer target: the map image decoder (PGM / PNG through stb_image behind
// load_map). The input is the image file; the YAML beside it is fixed.
#include "autodrive/map/map_io.hpp"

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string image = size > 0 && data[0] == 0x89 ? "map.png" : "map.pgm";
  autodrive::fuzz::write_temp(image, autodrive::fuzz::text(data, size));
  const std::string yaml =
      autodrive::fuzz::write_temp("map.yaml", "image: " + image +
                                                  "\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                                                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  autodrive::fuzz::expect_value_or_error([&] { (void)autodrive::map::load_map(yaml); });
  return 0;
}
