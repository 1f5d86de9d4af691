#include "spectrad/io/atomic_file.h"

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "spectrad/error.h"

namespace spectrad::io {

void write_path_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write,
                           bool overwrite, const std::string& suffix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!overwrite && fs::exists(path, ec)) throw InputError({path, 0, "output"}, "exists; overwrite is not allowed");
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) throw InputError({path, 0, "-o"}, "folder " + dir.string() + " does not exist");
  std::string name = ".";  // appended piecewise: GCC 12 gives a false -Wrestrict on "." + string
  name += target.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  name += suffix;
  const fs::path tmp = dir / name;
  try {
    write(tmp.string());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot rename " + tmp.string() + " to " + path);
  }
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool overwrite) {
  write_path_atomically(
      path,
      [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
          throw InputError({path, 0, "-o"},
                           "cannot write to folder " + std::filesystem::path(tmp).parent_path().string());
        write(out);
        out.flush();
        if (!out) throw Error("write failed for " + tmp);
      },
      overwrite);
}

}  // namespace spectrad::io
