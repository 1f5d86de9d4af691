// PLY meshes, ASCII and binary (io/mesh.h).
#include "fuzz_common.h"
#include "spectrad/io/mesh.h"

SPECTRAD_FUZZ_TARGET(ply) {
  const std::string path = spectrad::fuzz::scratch_file(data, size, ".ply");
  (void)spectrad::io::read_ply(path, false);
}
