// Links the installed spectrad and checks one published value: the CIE 1931 white point
// of illuminant D65 (CIE 15:2004 Table T.3: x = 0.31272, y = 0.32903); and that the library's
// public layout is the one this program sees (a SPECTRAD_NATIVE build must not change it).
#include <spectrad/spectrad.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace spectrad;
  // The library's public layout as compiled, against this program's view of the same headers.
  const AbiLayout lib = abi_layout(), here = abi_layout_here();
  std::printf("SampledSpectrum: library %zu bytes / align %zu, consumer %zu / %zu\n", lib.sampled_spectrum_size,
              lib.sampled_spectrum_align, here.sampled_spectrum_size, here.sampled_spectrum_align);
  if (lib.sampled_spectrum_size != here.sampled_spectrum_size ||
      lib.sampled_spectrum_align != here.sampled_spectrum_align)
    return 2;
  const XYZ w = white_point(resolve_spectrum("D65"), observer(ObserverId::Cie1931_2));
  const xyY p = to_xyY(w);
  std::printf("D65: x = %.5f, y = %.5f\n", p.x, p.y);
  return (std::abs(p.x - 0.31272) < 5e-5 && std::abs(p.y - 0.32903) < 5e-5) ? 0 : 1;
}
