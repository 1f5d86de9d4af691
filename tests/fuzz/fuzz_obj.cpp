// Wavefront OBJ meshes (io/mesh.h).
#include <cstdio>

#include "fuzz_common.h"
#include "spectrad/io/mesh.h"

SPECTRAD_FUZZ_TARGET(obj) {
  const std::string path = spectrad::fuzz::scratch_file(data, size, ".obj");
  (void)spectrad::io::read_mesh(path);
}
