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
// Wavelengths are nm; spectral densities are per nm; see docs/conventions.md.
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
#include "spectrad/io/exr.h"
#include "spectrad/io/mesh.h"
#include "spectrad/io/png.h"
#include "spectrad/numeric/constants.h"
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
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/spectrum/wavelength_grid.h"
