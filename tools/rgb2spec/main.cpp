// spectrad-rgb2spec SPACE OUT [RES]: fits the Jakob-Hanika coefficient table of working space
// SPACE (color/sigmoid.h) and writes it to OUT (atomically). Run by the build for every space.
#include <chrono>
#include <cstdio>
#include <exception>
#include <ostream>
#include <string>

#include "spectrad/color/color_space.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/error.h"
#include "spectrad/io/atomic_file.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: spectrad-rgb2spec SPACE OUT [RES]\n");
    return 2;
  }
  try {
    const spectrad::RgbSpace space = spectrad::parse_rgb_space(argv[1], "SPACE");
    const int res = argc == 4 ? std::stoi(argv[3]) : spectrad::SigmoidTable::kDefaultResolution;
    const auto t0 = std::chrono::steady_clock::now();
    const spectrad::SigmoidTable t = spectrad::SigmoidTable::generate(space, res);
    const std::string bytes = t.serialize();
    spectrad::io::write_file_atomically(
        argv[2], [&](std::ostream& o) { o.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("spectrad-rgb2spec: %s, %d^3 x 3 entries in %.1f s -> %s\n", argv[1], res, s, argv[2]);
    return 0;
  } catch (const spectrad::InputError& e) {
    std::fprintf(stderr, "spectrad-rgb2spec: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spectrad-rgb2spec: %s\n", e.what());
    return 1;
  }
}
