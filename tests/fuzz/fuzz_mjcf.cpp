// libFuzzer target: the MJCF reader on arbitrary bytes (see fuzz_robot.hpp).
#include "lego/io/mjcf.hpp"

#include "fuzz_robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Relative includes resolve under a directory that does not exist.
  return fuzz_robot_reader(data, size, [](std::string_view text) {
    return lego::io::parse_mjcf(text, "/nonexistent-lego-fuzz/fuzz.mjcf");
  });
}
