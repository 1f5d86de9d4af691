#pragma once
// Helpers of the request layer's tests (tests/api/): run a job by name, and the field and reason
// of an InputError a call must raise.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "spectrad/api/job.h"
#include "spectrad/error.h"

namespace spectrad::test {

inline api::Report run_job(const char* job, const api::Args& args) { return api::job(job).run(args); }
inline api::Report run(const char* job, const api::Args& args) { return run_job(job, args); }

/// A fresh, empty working folder for the scope (the files a job writes stay out of the build
/// tree); the previous working folder comes back after, and the folder is removed.
class InFreshFolder {
 public:
  explicit InFreshFolder(const std::string& name)
      : before_(std::filesystem::current_path()),
        path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
    std::filesystem::current_path(path_);
  }
  ~InFreshFolder() {
    std::error_code ec;
    std::filesystem::current_path(before_, ec);
    std::filesystem::remove_all(path_, ec);
  }
  InFreshFolder(const InFreshFolder&) = delete;
  InFreshFolder& operator=(const InFreshFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path before_, path_;
};

/// The files a job's examples read, made in the working folder: compare's a.exr and a2.exr (two
/// renders of the default scene with other seeds), shade's v.csv (four vertices of a sphere).
inline void make_example_inputs(const std::string& job) {
  if (job == "shade") {
    std::ofstream("v.csv") << "x,y,z,nx,ny,nz\n0,0,1,0,0,1\n0.6,0,0.8,0.6,0,0.8\n0,-0.6,0.8,0,-0.6,0.8\n";
    return;
  }
  if (job == "merge") {  // the merge job's example parts: two shards of a small render
    for (const char* shard : {"0/2", "1/2"})
      api::job("render").run({{"size", std::string("8x6")},
                              {"spp", 16.0},
                              {"shard", std::string(shard)},
                              {"output", std::string(shard[0] == '0' ? "p0.exr" : "p1.exr")}});
    return;
  }
  if (job == "convert") {  // a small pbrt-v4 scene
    std::ofstream("s.pbrt") << "LookAt 0 -4 1 0 0 0.5 0 0 1\nCamera \"perspective\" \"float fov\" [40]\n"
                               "WorldBegin\nLightSource \"point\" \"point3 from\" [1 -2 3]\n"
                               "Shape \"sphere\" \"float radius\" [0.5]\n";
    return;
  }
  if (job != "compare") return;
  for (const auto& [file, seed] : {std::pair{"a.exr", 1.0}, std::pair{"a2.exr", 2.0}})
    api::job("render").run({{"size", std::string("16x12")},
                            {"spp", 16.0},
                            {"seed", seed},
                            {"output", std::string(file)},
                            {"no_png", true}});
}

/// (field, reason) of the InputError `f` raises; a test failure if it raises none.
template <class F>
std::pair<std::string, std::string> refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.where().field, e.reason()};
  }
  FAIL("no InputError");
  return {};
}

/// The field the job refuses `args` with.
inline std::string refused_field(const char* job, const api::Args& args) {
  return refusal([&] { run_job(job, args); }).first;
}

}  // namespace spectrad::test
