#include "spectrad/color/ocio_pipeline.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <sstream>

#include "spectrad/color/color_space.h"
#include "spectrad/error.h"

namespace OCIO = OCIO_NAMESPACE;

namespace spectrad {

struct OcioPipeline::Impl {
  OCIO::ConstConfigRcPtr config;
  std::string origin;
  std::string xyz_space;
};

namespace {

constexpr const char* kXyzName = "CIE-XYZ-D65";

OCIO::MatrixTransformRcPtr matrix44(const Eigen::Matrix3d& m) {
  double m44[16] = {0};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m44[4 * r + c] = m(r, c);  // row-major: out = M * in
  m44[15] = 1.0;
  auto t = OCIO::MatrixTransform::Create();
  t->setMatrix(m44);
  return t;
}

OCIO::ExponentWithLinearTransformRcPtr srgb_curve_decode() {
  // IEC 61966-2-1: forward direction of this transform decodes (encoded -> linear).
  auto t = OCIO::ExponentWithLinearTransform::Create();
  const double g[4] = {2.4, 2.4, 2.4, 1.0};
  const double o[4] = {0.055, 0.055, 0.055, 0.0};
  t->setGamma(g);
  t->setOffset(o);
  t->setNegativeStyle(OCIO::NEGATIVE_LINEAR);
  return t;
}

OCIO::ConstConfigRcPtr make_builtin() {
  auto cfg = OCIO::Config::Create();
  cfg->setMajorVersion(2);
  cfg->setMinorVersion(1);
  cfg->setDescription(
      "spectrad built-in config, generated from the published primaries and whites "
      "(lib/spectrad/color/color_space.cpp). Reference: CIE XYZ, D65-relative, Y_white = 1.");
  cfg->setSearchPath(".");
  {
    auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    cs->setName(kXyzName);
    cs->setFamily("Reference");
    cs->setDescription("CIE 1931 XYZ tristimulus values relative to D65 (x,y = 0.3127, 0.3290), Y = 1 for white");
    cs->setEncoding("scene-linear");
    cfg->addColorSpace(cs);
  }
  for (RgbSpace s : {RgbSpace::LinRec709, RgbSpace::AcesCg, RgbSpace::LinRec2020, RgbSpace::LinP3D65}) {
    const RgbSpaceInfo& info = rgb_space_info(s);
    auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    cs->setName(info.name);
    cs->setFamily("Scene-linear");
    cs->setEncoding("scene-linear");
    cs->setDescription((std::string("Linear RGB; ") + info.reference).c_str());
    cs->setTransform(matrix44(rgb_to_xyz_matrix(s)), OCIO::COLORSPACE_DIR_TO_REFERENCE);
    cfg->addColorSpace(cs);
  }
  struct Display {
    const char* name;
    RgbSpace linear;
    const char* description;
  };
  for (const Display& d : {Display{"srgb", RgbSpace::LinRec709, "sRGB display encoding (IEC 61966-2-1)"},
                           Display{"display_p3", RgbSpace::LinP3D65, "Display P3: P3-D65 primaries, sRGB curve"}}) {
    auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    cs->setName(d.name);
    cs->setFamily("Display-encoded");
    cs->setEncoding("sdr-video");
    cs->setDescription(d.description);
    auto g = OCIO::GroupTransform::Create();
    g->appendTransform(srgb_curve_decode());
    g->appendTransform(matrix44(rgb_to_xyz_matrix(d.linear)));
    cs->setTransform(g, OCIO::COLORSPACE_DIR_TO_REFERENCE);
    cfg->addColorSpace(cs);
  }
  cfg->setRole(OCIO::ROLE_DEFAULT, "lin_rec709");
  cfg->setRole(OCIO::ROLE_SCENE_LINEAR, "lin_rec709");
  cfg->setRole(OCIO::ROLE_REFERENCE, kXyzName);
  cfg->setRole(OCIO::ROLE_INTERCHANGE_SCENE, kXyzName);
  cfg->setRole("cie_xyz_d65_interchange", kXyzName);
  cfg->setRole(OCIO::ROLE_DATA, kXyzName);
  cfg->addDisplayView("sRGB", "Standard", "srgb", "");
  cfg->addDisplayView("Display P3", "Standard", "display_p3", "");
  cfg->setActiveDisplays("sRGB, Display P3");
  cfg->setActiveViews("Standard");
  cfg->validate();
  return cfg;
}

}  // namespace

OcioPipeline OcioPipeline::builtin() {
  OcioPipeline p;
  try {
    p.impl_ = std::make_shared<const Impl>(Impl{make_builtin(), "builtin", kXyzName});
  } catch (const OCIO::Exception& e) {
    throw Error(std::string("OpenColorIO rejected the built-in config: ") + e.what());
  }
  return p;
}

OcioPipeline OcioPipeline::from_file(const std::string& path) {
  OcioPipeline p;
  try {
    auto cfg = OCIO::Config::CreateFromFile(path.c_str());
    cfg->validate();
    std::string xyz;
    if (cfg->getColorSpace(kXyzName))
      xyz = kXyzName;
    else if (auto ref = cfg->getColorSpace(OCIO::ROLE_REFERENCE))
      xyz = ref->getName();
    else
      throw InputError({path, 0, "roles.reference"},
                       "config has neither a 'CIE-XYZ-D65' colour space nor a reference role");
    p.impl_ = std::make_shared<const Impl>(Impl{cfg, path, xyz});
  } catch (const OCIO::Exception& e) {
    throw InputError({path, 0, ""}, std::string("OpenColorIO cannot load this config: ") + e.what());
  }
  return p;
}

std::string OcioPipeline::serialize() const {
  std::ostringstream s;
  impl_->config->serialize(s);
  return s.str();
}
const std::string& OcioPipeline::origin() const { return impl_->origin; }
const std::string& OcioPipeline::xyz_space() const { return impl_->xyz_space; }

std::vector<std::string> OcioPipeline::color_spaces() const {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(std::max(0, impl_->config->getNumColorSpaces())));
  for (int i = 0; i < impl_->config->getNumColorSpaces(); ++i)
    out.emplace_back(impl_->config->getColorSpaceNameByIndex(i));
  return out;
}

bool OcioPipeline::has_color_space(const std::string& name) const {
  return static_cast<bool>(impl_->config->getColorSpace(name.c_str()));
}

void OcioPipeline::convert(std::span<float> rgb, const std::string& src, const std::string& dst) const {
  if (rgb.size() % 3 != 0) throw Error("OcioPipeline::convert: buffer size is not a multiple of 3");
  for (const auto* n : {&src, &dst})
    if (!has_color_space(*n)) throw InputError({impl_->origin, 0, *n}, "no such colour space in the OCIO config");
  try {
    auto cpu = impl_->config->getProcessor(src.c_str(), dst.c_str())->getDefaultCPUProcessor();
    OCIO::PackedImageDesc img(rgb.data(), static_cast<long>(rgb.size() / 3), 1, 3);
    cpu->apply(img);
  } catch (const OCIO::Exception& e) {
    throw Error(std::string("OpenColorIO: ") + e.what());
  }
}

std::array<double, 3> OcioPipeline::from_xyz(const XYZ& c, const std::string& dst) const {
  float px[3] = {static_cast<float>(c.X), static_cast<float>(c.Y), static_cast<float>(c.Z)};
  convert(px, impl_->xyz_space, dst);
  return {px[0], px[1], px[2]};
}

}  // namespace spectrad
