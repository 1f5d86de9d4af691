// The shade job (spectrad/api/shade_job.h): the lecture's Phong equation for a vertex, written
// out here, through the job's own small language (lights, materials), the attenuation
// 1/(a + b r + c r^2) of a light at a position, one size rule with render (WxH, and the W,H shade
// took), and the refusals, each naming its parameter.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "spectrad/api/shade_job.h"
#include "support/jobs.h"

using namespace spectrad;

namespace {

// One vertex at the origin facing +z, and one at (1, 0, 0) facing +x.
void write_vertices() { std::ofstream("v.csv") << "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n1,0,0,1,0,0\n"; }

}  // namespace

TEST_CASE("shade job: the lecture's equation, vertex by vertex", "[api][shade]") {
  const test::InFreshFolder folder("spectrad-shade-job");
  write_vertices();
  api::ShadeRequest q;
  q.vertices = "v.csv";
  q.view = "dir:0,0,1";
  q.lights = {"dir:0,0,1:1,1,1", "pos:0,0,2:0.8,0.8,0.8:1,0.5,0.25"};
  q.ambient = "0.1";
  q.diffuse = "0.5,0.4,0.3";
  q.specular = "0.2";
  q.shininess = 10;
  q.global_ambient = "0.5,0.5,0.5";
  q.hdr = true;  // no clamping: the numbers as the equation gives them
  const api::Report r = api::shade(q);
  // Vertex 0: n = l = e = +z for both lights, r = 2 (n.l) n - l = +z, so each light adds
  // E (k_d + k_s); the point light at distance 2 has E = 0.8 / (1 + 0.5 * 2 + 0.25 * 4) = 0.8 / 3.
  const double E = 1.0 + 0.8 / 3.0;
  const double kd[3] = {0.5, 0.4, 0.3};
  const auto& v0 = r["colours"][0];
  for (int c = 0; c < 3; ++c) CHECK(v0[3 + c].get<double>() == Approx(0.5 * 0.1 + E * (kd[c] + 0.2)).epsilon(1e-12));
  // Vertex 1 faces +x: the directional light grazes it (n.l = 0), the point light at (0,0,2)
  // is at l = (-1, 0, 2)/sqrt(5) with n.l < 0: only the ambient term.
  const auto& v1 = r["colours"][1];
  for (int c = 0; c < 3; ++c) CHECK(v1[3 + c].get<double>() == Approx(0.05).epsilon(1e-12));
  CHECK(r["lights"] == 2);
  CHECK(r["vertices"] == 2);
}

TEST_CASE("shade job: one size rule, and the refusals name their parameter", "[api][shade]") {
  const test::InFreshFolder folder("spectrad-shade-job-refusals");
  write_vertices();
  api::ShadeRequest q;
  q.vertices = "v.csv";
  q.lights = {"dir:0,0,1:1,1,1"};
  q.diffuse = "0.5";
  for (const char* size : {"320x240", "320,240"}) {  // render's form and shade's own
    q.size = size;
    CHECK_NOTHROW(api::shade(q));
  }
  const auto field = [](const api::ShadeRequest& r) { return test::refusal([&] { api::shade(r); }).first; };
  api::ShadeRequest bad = q;
  bad.size = "320x0";
  CHECK(field(bad) == "size");
  bad = q;
  bad.lights = {"up:0,0,1:1,1,1"};
  CHECK(field(bad) == "light");
  bad = q;
  bad.materials = {"m:glossiness=3"};
  CHECK(field(bad) == "material");
  bad = q;
  bad.assign = {"nope:0-1"};
  CHECK(field(bad) == "assign");
  bad = q;
  bad.vertices = "missing.csv";
  CHECK(field(bad) == "vertices");
  bad = q;
  bad.hdr = true;
  bad.encoding = "srgb8";
  CHECK(field(bad) == "encoding");
  bad = q;
  bad.view = "dir:0,0,0";
  CHECK(field(bad) == "view");
  CHECK(test::refused_field("shade", {{"vertices", std::string("v.csv")}, {"samples", 2.5}}) == "samples");
  // "color" is the same parameter as "colour", without a warning.
  std::vector<std::string> warnings;
  api::job("shade").run({{"vertices", std::string("v.csv")}, {"color", std::string("1,0.8,0.2")}}, &warnings);
  CHECK(warnings.empty());
}
