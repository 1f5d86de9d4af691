#include "spectrad/render/output.h"

#include <algorithm>
#include <cstdio>

#include "spectrad/color/color_space.h"
#include "spectrad/error.h"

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
  // The RGB layers are in the working space: say so in the standard attribute.
  const RgbSpaceInfo& ws = rgb_space_info(s.space);
  e.chromaticities = std::array<float, 8>{static_cast<float>(ws.primaries[0].x), static_cast<float>(ws.primaries[0].y),
                                          static_cast<float>(ws.primaries[1].x), static_cast<float>(ws.primaries[1].y),
                                          static_cast<float>(ws.primaries[2].x), static_cast<float>(ws.primaries[2].y),
                                          static_cast<float>(ws.white.x),        static_cast<float>(ws.white.y)};
  return e;
}

Image paired_image(const LinearImage& x1, const LinearImage& x2, int pool) {
  if (x1.width != x2.width || x1.height != x2.height) throw Error("paired_image: the two images differ in size");
  const int w = x1.width, h = x1.height;
  const std::size_t n = x1.xyz.size();
  Image im;
  im.width = w;
  im.height = h;
  im.xyz.resize(n);
  std::vector<Eigen::Matrix3d> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a(x1.xyz[i].X, x1.xyz[i].Y, x1.xyz[i].Z), b(x2.xyz[i].X, x2.xyz[i].Y, x2.xyz[i].Z);
    const Eigen::Vector3d m = 0.5 * (a + b), e = a - b;
    im.xyz[i] = XYZ{m[0], m[1], m[2]};
    d[i] = e * e.transpose() / 4.0;
  }
  im.xyz_cov.resize(n);
  im.replicate_map.resize(n);
  im.spp_map.assign(n, 2);
  const auto index = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      int k = 0;
      for (int v = std::max(0, y - pool); v <= std::min(h - 1, y + pool); ++v)
        for (int u = std::max(0, x - pool); u <= std::min(w - 1, x + pool); ++u, ++k) C += d[index(u, v)];
      C /= k;
      const std::size_t i = index(x, y);
      im.xyz_cov[i] = {static_cast<float>(C(0, 0)), static_cast<float>(C(0, 1)), static_cast<float>(C(0, 2)),
                       static_cast<float>(C(1, 1)), static_cast<float>(C(1, 2)), static_cast<float>(C(2, 2))};
      im.replicate_map[i] = k + 1;  // k degrees of freedom
    }
  return im;
}

LinearImage linear_image(const io::ExrImage& e, const std::string& layer, const std::string& path) {
  auto has3 = [&](const std::string& prefix, const char* names) {
    for (int k = 0; k < 3; ++k)
      if (!e.channels.count(prefix + names[k])) return false;
    return true;
  };
  // Layers that hold X/Y/Z or R/G/B.
  std::vector<std::string> found;
  for (const auto& [name, data] : e.channels) {
    const auto dot = name.rfind('.');
    const std::string prefix = dot == std::string::npos ? "" : name.substr(0, dot + 1);
    if ((has3(prefix, "XYZ") || has3(prefix, "RGB")) && std::find(found.begin(), found.end(), prefix) == found.end())
      found.push_back(prefix);
  }
  std::string list;
  for (const auto& f : found)
    list += (list.empty() ? "" : ", ") + (f.empty() ? std::string("(unprefixed)") : f.substr(0, f.size() - 1));
  std::string prefix;
  if (!layer.empty()) {
    prefix = layer + ".";
    if (!has3(prefix, "XYZ") && !has3(prefix, "RGB"))
      throw InputError({path, 0, "layer"}, "no layer '" + layer + "' with X, Y, Z or R, G, B channels (layers: " +
                                               (list.empty() ? "none" : list) + ")");
  } else if (has3("", "XYZ") || has3("", "RGB")) {
    prefix = "";
  } else if (found.size() == 1) {
    prefix = found[0];
  } else {
    throw InputError({path, 0, "layer"}, found.empty() ? "no X, Y, Z or R, G, B channels"
                                                       : "several colour layers (" + list + "): choose one");
  }
  LinearImage im;
  im.width = e.width;
  im.height = e.height;
  im.layer = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
  const std::size_t n = static_cast<std::size_t>(e.width) * static_cast<std::size_t>(e.height);
  im.xyz.resize(n);
  if (has3(prefix, "XYZ")) {
    const auto &X = e.channels.at(prefix + "X"), &Y = e.channels.at(prefix + "Y"), &Z = e.channels.at(prefix + "Z");
    for (std::size_t i = 0; i < n; ++i) im.xyz[i] = XYZ{X[i], Y[i], Z[i]};
    return im;
  }
  im.rgb = true;
  std::array<Chromaticity, 3> prim{Chromaticity{0.64, 0.33}, Chromaticity{0.30, 0.60}, Chromaticity{0.15, 0.06}};
  if (e.chromaticities) {
    const auto& c = *e.chromaticities;
    prim = {Chromaticity{c[0], c[1]}, Chromaticity{c[2], c[3]}, Chromaticity{c[4], c[5]}};
    im.white = Chromaticity{c[6], c[7]};
  }
  Eigen::Matrix3d M;
  try {
    M = rgb_to_xyz_matrix(prim, im.white);
  } catch (const InputError& err) {
    throw InputError({path, 0, "chromaticities"}, err.reason());
  }
  const auto &R = e.channels.at(prefix + "R"), &G = e.channels.at(prefix + "G"), &B = e.channels.at(prefix + "B");
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d v = M * Eigen::Vector3d(R[i], G[i], B[i]);
    im.xyz[i] = XYZ{v[0], v[1], v[2]};
  }
  return im;
}

}  // namespace spectrad::render
