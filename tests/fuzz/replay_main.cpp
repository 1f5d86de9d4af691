// fuzz_replay <target> <file or folder>...: runs a fuzz target over every input (the corpus
// regression test). Exit 0 when every input is accepted or rejected with InputError.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

#include "fuzz_common.h"

namespace spectrad::fuzz {
std::map<std::string, Body>& targets() {
  static std::map<std::string, Body> t;
  return t;
}
bool register_target(const char* name, Body body) {
  targets()[name] = body;
  return true;
}
}  // namespace spectrad::fuzz

int main(int argc, char** argv) {
  using namespace spectrad::fuzz;
  if (argc < 3 || !targets().count(argv[1])) {
    std::fprintf(stderr, "usage: fuzz_replay <target> <file or folder>...; targets:");
    for (const auto& [n, b] : targets()) std::fprintf(stderr, " %s", n.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const Body body = targets()[argv[1]];
  std::vector<std::filesystem::path> inputs;
  for (int i = 2; i < argc; ++i) {
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& e : std::filesystem::directory_iterator(argv[i]))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else {
      inputs.emplace_back(argv[i]);
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "fuzz_replay: no inputs\n");
    return 2;
  }
  for (const auto& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "%s\n", p.string().c_str());
    try {
      body(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_replay: %s: uncaught %s\n", p.string().c_str(), e.what());
      return 1;
    }
  }
  std::printf("%zu inputs replayed through %s\n", inputs.size(), argv[1]);
  return 0;
}
