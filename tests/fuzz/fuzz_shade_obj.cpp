// The per-vertex Phong job's OBJ reader (render/shade_mesh.h): faces, usemtl, computed normals.
#include <cstdio>

#include "fuzz_common.h"
#include "spectrad/render/shade_mesh.h"

SPECTRAD_FUZZ_TARGET(shade_obj) {
  const std::string path = spectrad::fuzz::scratch_file(data, size, ".obj");
  (void)spectrad::shade::read_shade_mesh(path);
}
