#include "spectrad/render/output.h"

#include <cstdio>

#include "spectrad/color/color_space.h"

namespace spectrad::render {

std::string spectral_channel_name(double nm) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", nm);
  std::string s = buf;
  const auto dot = s.find('.');
  if (dot != std::string::npos) s[dot] = ',';
  return "S0." + s + "nm";
}

io::ExrImage make_exr(const scene::Scene& s, const Image* sp, const Image* rg, const Comparison* cmp,
                      const OcioPipeline& ocio, const std::map<std::string, std::string>& attributes, double lambda_min,
                      double lambda_max) {
  io::ExrImage e;
  e.width = s.camera.width;
  e.height = s.camera.height;
  const std::size_t n = static_cast<std::size_t>(e.width) * e.height;
  auto layer3 = [&](const std::string& prefix, const char* names, const std::vector<float>& interleaved) {
    for (int k = 0; k < 3; ++k) {
      std::vector<float> ch(n);
      for (std::size_t i = 0; i < n; ++i) ch[i] = interleaved[3 * i + static_cast<std::size_t>(k)];
      std::string name = prefix;
      name += '.';
      name += names[k];
      e.channels[name] = std::move(ch);
    }
  };
  auto xyz_buffer = [&](const Image& im) {
    std::vector<float> b(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      b[3 * i] = static_cast<float>(im.xyz[i].X);
      b[3 * i + 1] = static_cast<float>(im.xyz[i].Y);
      b[3 * i + 2] = static_cast<float>(im.xyz[i].Z);
    }
    return b;
  };
  if (sp) {
    std::vector<float> xyz = xyz_buffer(*sp);
    layer3("XYZ", "XYZ", xyz);
    ocio.convert(xyz, ocio.xyz_space(), to_string(s.space));
    layer3("spectral", "RGB", xyz);
    if (sp->bin_count > 0) {
      const double w = (lambda_max - lambda_min) / sp->bin_count;
      for (int b = 0; b < sp->bin_count; ++b) {
        std::vector<float> ch(n);
        for (std::size_t i = 0; i < n; ++i)
          ch[i] = sp->bins[i * static_cast<std::size_t>(sp->bin_count) + static_cast<std::size_t>(b)];
        e.channels[spectral_channel_name(lambda_min + (b + 0.5) * w)] = std::move(ch);
      }
      e.attributes["spectralLayoutVersion"] = "1.0";
      e.attributes["emissiveUnits"] = "W.m^-2.sr^-1";
      e.attributes["spectrad.spectralUnits"] = "W m^-2 sr^-1 nm^-1 (bin means)";
    }
  }
  if (rg) {
    std::vector<float> c(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) c[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(rg->rgb[i][k]);
    layer3("rgb", "RGB", c);
    layer3("rgbXYZ", "XYZ", xyz_buffer(*rg));
  }
  if (cmp) {
    e.channels["deltaE2000"] = cmp->delta_e2000;
    if (!cmp->noise_map.empty()) e.channels["deltaE2000Noise"] = cmp->noise_map;
    if (!cmp->significance_map.empty()) e.channels["significance"] = cmp->significance_map;
  }
  auto spp_channel = [&](const Image* im, const char* name) {
    if (!im || im->spp_map.size() != n) return;
    std::vector<float> ch(n);
    for (std::size_t i = 0; i < n; ++i) ch[i] = static_cast<float>(im->spp_map[i]);
    e.channels[name] = std::move(ch);
  };
  spp_channel(sp, "spp.spectral");
  spp_channel(rg, "spp.rgb");
  for (const auto& [k, v] : attributes) e.attributes[k] = v;
  return e;
}

}  // namespace spectrad::render
