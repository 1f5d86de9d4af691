// The texture code's own parsing: a spectral OpenEXR channel name's wavelength
// (texture::spectral_channel_nm, Fichet et al. 2021's "T.<value>nm" with ',' or '.') and the
// sigmoid table's binary form (SigmoidTable::parse). Images themselves are OpenImageIO's.
#include <cmath>
#include <cstdlib>
#include <string>

#include "fuzz_common.h"
#include "spectrad/color/sigmoid.h"
#include "spectrad/texture/texture.h"

SPECTRAD_FUZZ_TARGET(texture_names) {
  const auto text = spectrad::fuzz::as_text(data, size);
  if (const auto nm = spectrad::texture::spectral_channel_nm(std::string(text), "T"))
    if (!(std::isfinite(*nm) && *nm > 0.0)) std::abort();  // a wavelength is finite and positive
  try {
    const spectrad::SigmoidTable t = spectrad::SigmoidTable::parse(text, "fuzz.sigmoid");
    const spectrad::SigmoidPolynomial s = t.lookup(Eigen::Vector3d(0.3, 0.6, 0.1));
    if (!std::isfinite(s(550.0))) std::abort();
  } catch (const spectrad::InputError&) {
  }
}
