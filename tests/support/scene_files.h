#pragma once
// Scene files for the import tests (tests/scene/*_import_test.cpp): a scene text written to a fresh
// folder, and small renders compared bit for bit.
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"

namespace spectrad::test {

/// A small render of `s` in one colour model at a fixed seed (2 threads: the image does not depend
/// on the thread count).
inline render::Image draw(const scene::Scene& s, render::ColorModel model, int spp = 2) {
  render::RenderOptions o;
  o.model = model;
  o.spp = spp;
  o.threads = 2;
  o.bounces = 2;
  o.wavelengths = 4;
  o.seed = 5;
  return render::render(s, o);
}

/// Two renders hold the same XYZ in every pixel, bit for bit, and are not black.
inline void same_image(const render::Image& a, const render::Image& b) {
  REQUIRE(a.xyz.size() == b.xyz.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.xyz.size(); ++i)
    if (!(a.xyz[i].X == b.xyz[i].X && a.xyz[i].Y == b.xyz[i].Y && a.xyz[i].Z == b.xyz[i].Z)) ++differ;
  CHECK(differ == 0);
  double sum = 0.0;
  for (const XYZ& x : a.xyz) sum += x.Y;
  CHECK(sum > 0.0);
}

/// A scene text written as `name` in a fresh temporary folder, removed with it.
struct TempScene {
  std::filesystem::path dir;
  std::string path;
  explicit TempScene(const std::string& text, const std::string& name = "s.pbrt") {
    dir = std::filesystem::temp_directory_path() /
          ("spectrad-import-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(dir);
    path = (dir / name).string();
    std::ofstream(path) << text;
  }
  TempScene(const TempScene&) = delete;
  TempScene& operator=(const TempScene&) = delete;
  ~TempScene() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace spectrad::test
