#pragma once
// spectrad: spectral radiometry and colorimetry.
//
//   #include <spectrad/spectrad.h>
//   using namespace spectrad;
//   Spectrum d65 = resolve_spectrum("D65");
//   Spectrum red = resolve_spectrum("TCS09");
//   XYZ c = reflectance_xyz(red, d65, observer(ObserverId::Cie1931_2));   // Y = 100 for white
//   Lab lab = to_Lab(c, white_point(d65, observer(ObserverId::Cie1931_2)));
//   CctResult t = cct_of_spectrum(resolve_spectrum("F11"));             // 4000 K, Duv
//   CriResult cri = colour_rendering_index(resolve_spectrum("F2"));     // Ra ~ 64
//
// BRDFs (brdf/registry.h), the reflection integral (integrate/albedo.h, reflected.h), lights
// (light/) and radiometry (radiometry/):
//   brdf::BuiltModel m = brdf::build_from_values(brdf::model("ggx"), {{"alpha", 0.2}, {"metal", "Au"},
//                                                                    {"fresnel", "conductor"}}, false);
//   SampledWavelengths l = SampledWavelengths::single(550.0);
//   integrators::Estimate e = integrators::directional_albedo(*m.outside, {0, 0, 1}, l, {});  // value, error
//   double omega = solid_angle_disk({0, 0, 1}, {0, 0, -1}, 0.5, {0, 0, 0});  // sr, a disk seen on axis
//   double E = irradiance_point(10.0, {0, 0, 2}, {0, 0, 0}, {0, 0, 1});  // 2.5 W/m^2
// Every command-line job is a C++ call too (api/job.h): api::job("brdf albedo").run(args); a
// render with its images: api::render_scene(request) (api/render_job.h).
//
// Wavelengths are nm; spectral densities are per nm; see docs/conventions.md. Headers under a
// detail/ folder are the library's own and are not installed.
#include "spectrad/api/compare_job.h"
#include "spectrad/api/job.h"
#include "spectrad/api/render_job.h"
#include "spectrad/api/shade_job.h"
#include "spectrad/api/vocabularies.h"
#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/fresnel.h"
#include "spectrad/brdf/merl.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/brdf/registry.h"
#include "spectrad/brdf/table.h"
#include "spectrad/color/adaptation.h"
#include "spectrad/color/cct.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/cri.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/diverge.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/types.h"
#include "spectrad/color/upsample.h"
#include "spectrad/error.h"
#include "spectrad/geometry/shape.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/integrate/incident_albedo.h"
#include "spectrad/integrate/reflected.h"
#include "spectrad/io/exr.h"
#include "spectrad/io/mesh.h"
#include "spectrad/io/png.h"
#include "spectrad/light/delta.h"
#include "spectrad/light/infinite.h"
#include "spectrad/light/light.h"
#include "spectrad/light/shape_light.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/dispersion.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/optics/optics.h"
#include "spectrad/radiometry/analytic_sources.h"
#include "spectrad/radiometry/blackbody.h"
#include "spectrad/radiometry/config_factors.h"
#include "spectrad/radiometry/flux.h"
#include "spectrad/radiometry/photometry.h"
#include "spectrad/radiometry/solid_angle.h"
#include "spectrad/render/compare.h"
#include "spectrad/render/output.h"
#include "spectrad/render/phong_shade.h"
#include "spectrad/render/preview.h"
#include "spectrad/render/renderer.h"
#include "spectrad/scene/scene.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"
#include "spectrad/spectrum/csv.h"
#include "spectrad/spectrum/integrate.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/spectrum/visible.h"
#include "spectrad/spectrum/wavelength_grid.h"
#include "spectrad/validate/brdf_check.h"
#include "spectrad/vocabulary.h"
