#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "spectrad/error.h"
#include "spectrad/io/exr.h"

using namespace spectrad::io;

TEST_CASE("EXR: layered float channels and string attributes round-trip", "[io][exr]") {
  ExrImage im;
  im.width = 5;
  im.height = 3;
  for (const char* c : {"spectral.R", "spectral.G", "spectral.B", "deltaE2000"}) {
    auto& v = im.channels[c];
    for (int i = 0; i < 15; ++i) v.push_back(static_cast<float>(i) * 0.25f + (c[0] == 'd' ? 10.0f : 0.0f));
  }
  im.attributes["spectrad:observer"] = "cie1931-2";
  im.attributes["spectrad:workingSpace"] = "lin_rec709";
  write_exr("spectrad_test.exr", im);
  const ExrImage r = read_exr("spectrad_test.exr");
  CHECK(r.width == 5);
  CHECK(r.height == 3);
  REQUIRE(r.channels.count("deltaE2000"));
  CHECK(r.channels.at("deltaE2000")[7] == 11.75f);
  CHECK(r.channels.at("spectral.G")[14] == 3.5f);
  CHECK(r.attributes.at("spectrad:observer") == "cie1931-2");
  std::remove("spectrad_test.exr");
}

TEST_CASE("EXR: bad input is refused before anything is written", "[io][exr][bad-input]") {
  ExrImage im;
  im.width = 2;
  im.height = 2;
  im.channels["Y"] = {1.0f, 2.0f, std::nanf(""), 4.0f};
  CHECK_THROWS_WITH(write_exr("spectrad_nan.exr", im), Catch::Contains("Y") && Catch::Contains("(0, 1)"));
  CHECK_FALSE(std::ifstream("spectrad_nan.exr").good());
  im.channels["Y"] = {1.0f};
  CHECK_THROWS_AS(write_exr("spectrad_nan.exr", im), spectrad::InputError);
  {
    std::ofstream f("spectrad_junk.exr");
    f << "not an exr";
  }
  CHECK_THROWS_AS(read_exr("spectrad_junk.exr"), spectrad::InputError);
  std::remove("spectrad_junk.exr");
}

TEST_CASE("EXR: truncated files and images over the pixel limit are InputErrors", "[io][exr][bad-input]") {
  ExrImage im;
  im.width = 64;
  im.height = 48;
  for (int i = 0; i < 64 * 48; ++i) im.channels["Y"].push_back(static_cast<float>(i % 97) * 0.01f);
  write_exr("spectrad_trunc.exr", im);
  CHECK_THROWS_WITH(read_exr("spectrad_trunc.exr", 1000), Catch::Contains("limit"));  // 3072 pixels > 1000
  std::string bytes;
  {
    std::ifstream f("spectrad_trunc.exr", std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    bytes = ss.str();
  }
  for (const std::size_t keep : {std::size_t{8}, bytes.size() / 3, bytes.size() - 16}) {
    {
      std::ofstream f("spectrad_trunc.exr", std::ios::binary | std::ios::trunc);
      f.write(bytes.data(), static_cast<std::streamsize>(keep));
    }
    INFO("kept " << keep << " of " << bytes.size() << " bytes");
    CHECK_THROWS_AS(read_exr("spectrad_trunc.exr"), spectrad::InputError);
  }
  std::remove("spectrad_trunc.exr");
}
