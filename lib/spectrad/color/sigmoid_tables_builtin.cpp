// The sigmoid tables, made by spectrad-rgb2spec at build time, embedded with the assembler's
// .incbin (lib/CMakeLists.txt passes each file's path as SPECTRAD_SIGMOID_<SPACE>).
#include "spectrad/color/detail/sigmoid_tables.h"

#include <cstddef>

#define SPECTRAD_INCBIN(sym, file)                                                                           \
  __asm__(".pushsection .rodata\n.balign 64\n.globl " #sym "\n" #sym ":\n.incbin \"" file "\"\n.globl " #sym \
          "_end\n" #sym "_end:\n.popsection\n")

SPECTRAD_INCBIN(spectrad_sigmoid_lin_rec709, SPECTRAD_SIGMOID_LIN_REC709);
SPECTRAD_INCBIN(spectrad_sigmoid_acescg, SPECTRAD_SIGMOID_ACESCG);
SPECTRAD_INCBIN(spectrad_sigmoid_lin_rec2020, SPECTRAD_SIGMOID_LIN_REC2020);
SPECTRAD_INCBIN(spectrad_sigmoid_lin_p3d65, SPECTRAD_SIGMOID_LIN_P3D65);

extern "C" {
extern const char spectrad_sigmoid_lin_rec709[], spectrad_sigmoid_lin_rec709_end[];
extern const char spectrad_sigmoid_acescg[], spectrad_sigmoid_acescg_end[];
extern const char spectrad_sigmoid_lin_rec2020[], spectrad_sigmoid_lin_rec2020_end[];
extern const char spectrad_sigmoid_lin_p3d65[], spectrad_sigmoid_lin_p3d65_end[];
}

namespace spectrad::detail {

std::string_view embedded_sigmoid_table(RgbSpace space) {
  auto view = [](const char* b, const char* e) { return std::string_view(b, static_cast<std::size_t>(e - b)); };
  switch (space) {
    case RgbSpace::LinRec709: return view(spectrad_sigmoid_lin_rec709, spectrad_sigmoid_lin_rec709_end);
    case RgbSpace::AcesCg: return view(spectrad_sigmoid_acescg, spectrad_sigmoid_acescg_end);
    case RgbSpace::LinRec2020: return view(spectrad_sigmoid_lin_rec2020, spectrad_sigmoid_lin_rec2020_end);
    case RgbSpace::LinP3D65: return view(spectrad_sigmoid_lin_p3d65, spectrad_sigmoid_lin_p3d65_end);
  }
  return {};
}

}  // namespace spectrad::detail
