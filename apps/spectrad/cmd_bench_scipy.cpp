// `spectrad bench --only scipy`: spectrad's deterministic albedo rules against scipy's nested
// adaptive quadrature on the same integrands, by bench/scipy_side_by_side.py through the C
// interface of bench/scipy_integrand.cpp (both paths fixed at configure time: the section
// runs from the build tree).
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cmd_bench.h"
#include "spectrad/error.h"

#ifndef SPECTRAD_SCIPY_PYTHON
#define SPECTRAD_SCIPY_PYTHON ""
#define SPECTRAD_SCIPY_SCRIPT ""
#define SPECTRAD_SCIPY_LIB ""
#endif

namespace spectrad::cli {

namespace {
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

Json scipy_bench(const std::vector<std::string>& cases) {
  const std::string py = SPECTRAD_SCIPY_PYTHON, script = SPECTRAD_SCIPY_SCRIPT, lib = SPECTRAD_SCIPY_LIB;
  if (py.empty()) return Json{{"skipped", "no Python 3 with scipy was found when spectrad was configured"}};
  for (const std::string& f : {py, script, lib})
    if (!std::filesystem::exists(f))
      return Json{{"skipped", f + " does not exist (the section runs from the build tree)"}};
  std::string cmd = quoted(py) + " " + quoted(script) + " --lib " + quoted(lib);
  for (const auto& c : cases)
    if (c.rfind("xyz", 0) != 0 && c.rfind("merl", 0) != 0) cmd += " --case " + quoted(c);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(cmd.c_str(), "r"), ::pclose);
  if (!pipe) throw Error("bench: cannot run " + script);
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  const int rc = ::pclose(pipe.release());
  if (rc != 0) throw Error("bench: " + script + " failed (status " + std::to_string(rc) + ")");
  Json j = Json::parse(out, nullptr, false);
  if (j.is_discarded()) throw Error("bench: " + script + " printed no JSON");
  j["python"] = py;
  return j;
}

}  // namespace spectrad::cli
