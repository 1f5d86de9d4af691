#pragma once
// The sigmoid coefficient tables embedded in the library (color/sigmoid.h): their bytes, as
// `spectrad-rgb2spec` wrote them at build time. Internal to color/.
#include <string_view>

#include "spectrad/color/types.h"

namespace spectrad::detail {

/// The serialized table of `space` (SigmoidTable::serialize), or empty when this program
/// was linked without the tables (the generator itself).
std::string_view embedded_sigmoid_table(RgbSpace space);

}  // namespace spectrad::detail
